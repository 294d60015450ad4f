# fault: a section given twice
# expect: key 'nscd' is given twice .lines 4 and 6.
talus:
  nscd:
    dt: 1.0e-4
  nscd:
    tol: 1.0e-6
