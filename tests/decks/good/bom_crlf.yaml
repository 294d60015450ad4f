# good/minimal.yaml with a byte-order mark and CRLF line ends: loads as it does
talus:
  run:
    seed: 7
  nscd:
    dt: 1.0e-4
    solver: jacobi
