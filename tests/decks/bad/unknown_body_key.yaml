# fault: unknown key inside a named body
# expect: key 'scene/bodies/b/colour': unknown key
talus:
  scene:
    kind: bodies
    bodies:
      b:
        position: [0.0, 0.1]
        colour: red
