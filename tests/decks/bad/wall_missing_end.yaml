# fault: required key missing in a named wall: scene/walls/floor/b
# expect: key 'scene/walls/floor/b': is required \(second end point \(m\)\)
talus:
  scene:
    kind: bodies
    walls:
      floor:
        a: [-1.0, 0.0]
