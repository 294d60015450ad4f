# A disk rolling without slip down a 30 degree incline: a = (2/3) g sin 30 = 3.27 m/s^2.
talus:
  physics:
    friction_wall: 0.5
  scene:
    kind: bodies
    bodies:
      disk:
        position: [0.005, 0.0086602540378]
        radius: 0.01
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
