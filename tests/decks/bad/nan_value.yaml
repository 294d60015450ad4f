# fault: .nan for a number
# expect: key 'nscd/tol': expected a number, got '\.nan'
talus:
  nscd:
    tol: .nan
