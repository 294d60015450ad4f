# fault: a negative disk radius
# expect: key 'scene/bodies/ball/radius': value -0.01 is out of range \[1e-09, 1000\]
talus:
  scene:
    kind: bodies
    bodies:
      ball:
        position: [0.0, 0.1]
        radius: -0.01
