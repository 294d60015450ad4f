# fault: array of the wrong length (3D gravity in a 2D solver)
# expect: key 'physics/gravity': expected 2 numbers, got 3
talus:
  physics:
    gravity: [0, -9.81, 0]
