# fault: wrong type: a string where a number is expected
# expect: key 'nscd/dt': expected a number
talus:
  nscd:
    dt: fast
