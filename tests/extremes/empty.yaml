# No grain at all: a floor alone runs to its end time with nothing to solve.
talus:
  run:
    end_time: 0.1
    snapshot_every: 0.0
    progress_every: 0.0
  scene:
    kind: bodies
    walls:
      floor:
        a: [-0.1, 0.0]
        b: [0.1, 0.0]
