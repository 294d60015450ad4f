# Two disks that start 60 % of a diameter into each other, no gravity: a state no
# solver produces, for the blow-up guard (run/max_overlap) to stop at once.
talus:
  physics:
    gravity: [0.0, 0.0]
  scene:
    kind: bodies
    bodies:
      left:
        position: [0.0, 0.0]
        disks: 1
        radius: 0.01
      right:
        position: [0.008, 0.0]
        disks: 1
        radius: 0.01
  run:
    end_time: 0.01
    snapshot_every: 0.0
