# fault: .nan for a number
# expect: key 'nscd/tol': expected a
talus:
  nscd:
    tol: .nan
