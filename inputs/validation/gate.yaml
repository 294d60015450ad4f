# A stack of grains held by a gate that is removed at t = 0.2 s.
talus:
  scene:
    kind: bodies
    bodies:
      pile:
        position: [0.0035, 0.00108]
        disks: 3
        radius: 1.075e-3
        count: 12
        pitch: [0.0, 0.00216]
    walls:
      floor:
        a: [-0.01, 0.0]
        b: [0.2, 0.0]
      left:
        a: [-0.0001, 0.0]
        b: [-0.0001, 0.1]
      gate:
        a: [0.0071, 0.0]
        b: [0.0071, 0.1]
        remove_at: 0.2
  run:
    end_time: 0.6
    snapshot_every: 0.02
