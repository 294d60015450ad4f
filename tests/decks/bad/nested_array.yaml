# fault: a 2D array where a list of numbers is expected
# expect: key 'physics/gravity': expected a list of numbers \[a, b, \.\.\.\]
talus:
  physics:
    gravity: [[0.0, -9.81]]
