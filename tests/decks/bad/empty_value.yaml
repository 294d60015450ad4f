# fault: a key with no value
# expect: key 'nscd/dt': expected a number
talus:
  nscd:
    dt:
