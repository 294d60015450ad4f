# A bodies scene that also carries a column and a fluid section: neither is read by a
# 'bodies' scene, so each is named in a warning (not an error, not silently ignored).
talus:
  scene:
    kind: bodies
    bodies:
      grain:
        position: [0.0, 0.01]
    walls:
      floor:
        a: [-0.1, 0.0]
        b: [0.1, 0.0]
  column:
    width: 0.05
  fluid:
    density: 1000.0
