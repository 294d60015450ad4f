# fault: enumeration violation: there is no 'sor' solver
# expect: key 'nscd/solver': 'sor' is not one of: gauss_seidel, jacobi
talus:
  nscd:
    solver: sor
