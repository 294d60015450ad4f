# A small valid deck: the base of the --set tests.
talus:
  run:
    seed: 7
  nscd:
    dt: 1.0e-4
    solver: jacobi
