# fault: a number beyond the range of a double
# expect: key 'nscd/dt': value '1e400' is beyond the range of a double
talus:
  nscd:
    dt: 1e400
