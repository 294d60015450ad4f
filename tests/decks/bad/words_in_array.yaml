# fault: a list of words where a list of numbers is expected
# expect: key 'physics/gravity': expected a list of numbers
talus:
  physics:
    gravity: [down, 9.81]
