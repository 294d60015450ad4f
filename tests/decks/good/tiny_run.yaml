# A 'bodies' deck that runs in about a second: one disk dropping on a floor.
# friction_grain has nine digits: the resolved deck.yaml must keep them all.
talus:
  run:
    end_time: 0.001
    snapshot_every: 0
  physics:
    friction_grain: 0.123456789
  scene:
    kind: bodies
    bodies:
      b:
        position: [0.0, 0.1]
    walls:
      floor:
        a: [-1.0, 0.0]
        b: [1.0, 0.0]
