# fault: a list of words where a list of numbers is expected
# expect: key 'physics/gravity': expected a list of numbers \[a, b, \.\.\.\]
talus:
  physics:
    gravity: [down, 9.81]
