# A 3-disk grain falls freely for 0.5 s: y(t) = y0 - g t^2/2 within O(dt).
talus:
  scene:
    kind: bodies
    bodies:
      grain:
        position: [0.0, 2.0]
        disks: 3
        radius: 1.075e-3
        angle: 30.0
  nscd:
    dt: 1.0e-3
  run:
    end_time: 0.5
    snapshot_every: 0.0
