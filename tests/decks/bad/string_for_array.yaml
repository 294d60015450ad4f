# fault: wrong type: a word where a list of numbers is expected
# expect: key 'scene/bodies/b/velocity': expected a list of numbers \[a, b, \.\.\.\]
talus:
  scene:
    kind: bodies
    bodies:
      b:
        position: [0.0, 0.1]
        velocity: fast
