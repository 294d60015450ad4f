# fault: one number where a list of two is expected
# expect: key 'scene/bodies/b/velocity': expected 2 numbers, got 1
talus:
  scene:
    kind: bodies
    bodies:
      b:
        position: [0.0, 0.1]
        velocity: 0.5
