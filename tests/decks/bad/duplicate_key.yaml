# fault: a key given twice in one section
# expect: key 'nscd/dt' is given twice .lines 5 and 6.
talus:
  nscd:
    dt: 1.0e-4
    dt: 2.0e-4
