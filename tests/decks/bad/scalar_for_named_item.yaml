# fault: a named body given as a scalar instead of a section
# expect: key 'scene/bodies/b': expected a section \(a map of keys\)
talus:
  scene:
    kind: bodies
    bodies:
      b: 3
