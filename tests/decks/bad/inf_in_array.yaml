# fault: -.inf inside a list of numbers
# expect: key 'physics/gravity': expected a
talus:
  physics:
    gravity: [0.0, -.inf]
