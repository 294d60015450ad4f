# A valid 'bodies' deck with one body and one wall.
talus:
  scene:
    kind: bodies
    bodies:
      b:
        position: [0.0, 0.1]
        velocity: [0, 0]
    walls:
      floor:
        a: [-1.0, 0.0]
        b: [1.0, 0.0]
