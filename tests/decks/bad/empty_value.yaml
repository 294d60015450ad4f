# fault: a key with no value
# expect: key 'nscd/dt': expected a number, got a section
talus:
  nscd:
    dt:
