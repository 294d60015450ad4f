# fault: a negative count of copies
# expect: key 'scene/bodies/stack/count': value -2 is out of range \[1, 1e\+07\]
talus:
  scene:
    kind: bodies
    bodies:
      stack:
        position: [0.0, 0.1]
        count: -2
