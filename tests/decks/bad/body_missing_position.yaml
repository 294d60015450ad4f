# fault: required key missing in a named item: scene/bodies/b/position
# expect: key 'scene/bodies/b/position': is required \(centre of the first body \(m\)\)
talus:
  scene:
    kind: bodies
    bodies:
      a:
        position: [0.0, 0.1]
      b:
        radius: 1.0e-3
