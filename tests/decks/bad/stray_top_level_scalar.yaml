# fault: a key mis-indented to the top level beside talus: (should be under nscd);
# Teuchos drops top-level scalars, so the value would be silently ignored
# expect: line 7 \('solver: jacobi'\) is outside the top-level 'talus:' section \(indent it\)
talus:
  nscd:
    dt: 1.0e-4
solver: jacobi
