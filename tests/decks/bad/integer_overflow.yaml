# fault: an integer too large for the key's range (and for a 32-bit int)
# expect: key 'run/seed': .+
talus:
  run:
    seed: 3000000000
