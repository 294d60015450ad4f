# fault: wrong top-level key
# expect: the top-level key must be 'talus:' .found 'talsu'.
talsu:
  nscd:
    dt: 1.0e-4
