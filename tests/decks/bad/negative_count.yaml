# fault: a negative count of copies
# expect: key 'scene/bodies/stack/count': value -2 is out of range
talus:
  scene:
    kind: bodies
    bodies:
      stack:
        position: [0.0, 0.1]
        count: -2
