# fault: wrong type: a string where a number is expected
# expect: key 'nscd/dt': expected a number, got 'fast'
talus:
  nscd:
    dt: fast
