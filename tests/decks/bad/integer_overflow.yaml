# fault: an integer too large for the key's range (and for a 32-bit int)
# expect: key 'run/seed': value 3000000000 is out of range
talus:
  run:
    seed: 3000000000
