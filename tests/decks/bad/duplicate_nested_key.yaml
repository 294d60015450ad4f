# fault: a key given twice deep inside a named item
# expect: key 'scene/bodies/ball/radius' is given twice .lines 9 and 10.
talus:
  scene:
    kind: bodies
    bodies:
      ball:
        position: [0.0, 0.1]
        radius: 0.01
        radius: 0.02
