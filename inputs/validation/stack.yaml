# Ten disks stacked on a floor stay at rest for 1 s; the floor carries 10 m g.
talus:
  scene:
    kind: bodies
    bodies:
      column:
        position: [0.0, 0.01]
        radius: 0.01
        count: 10
        pitch: [0.0, 0.02]
    walls:
      floor:
        a: [-1.0, 0.0]
        b: [1.0, 0.0]
  nscd:
    dt: 1.0e-3
    tol: 1.0e-12
  run:
    end_time: 1.0
    snapshot_every: 0.0
    export_contact_step: 500
