# Head-on, perfectly inelastic collision of a 3-disk and a 4-disk grain without
# gravity: momentum is conserved and they move on together.
talus:
  physics:
    gravity: [0.0, 0.0]
  scene:
    kind: bodies
    bodies:
      left:
        position: [-0.05, 0.0]
        disks: 3
        radius: 0.01
        velocity: [1.0, 0.0]
      right:
        position: [0.05, 0.0]
        disks: 4
        radius: 0.01
        velocity: [-0.5, 0.0]
  nscd:
    dt: 1.0e-4
    tol: 1.0e-12
  run:
    end_time: 0.1
    snapshot_every: 0.01
