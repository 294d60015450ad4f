# fault: a key mis-indented to the top level beside talus: (should be under nscd);
# Teuchos drops top-level scalars, so the value would be silently ignored
# expect: .*solver
talus:
  nscd:
    dt: 1.0e-4
solver: jacobi
