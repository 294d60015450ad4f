# A 3-disk block lying flat on a 30 degree incline with mu_w = 0.3 slides with
# a = g (sin 30 - 0.3 cos 30) = 2.356287 m/s^2: v(1 s) = 2.356287 m/s down the slope.
talus:
  physics:
    friction_wall: 0.3
  scene:
    kind: bodies
    bodies:
      block:
        position: [0.005, 0.0086602540378]
        disks: 3
        radius: 0.01
        angle: -30.0
    walls:
      incline:
        a: [-0.866025403784, 0.5]
        b: [8.66025403784, -5.0]
  nscd:
    dt: 1.0e-3
    tol: 1.0e-12
  run:
    end_time: 1.0
    snapshot_every: 0.0
