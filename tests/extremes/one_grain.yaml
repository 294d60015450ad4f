# One 3-disk grain dropped tilted from 5 cm onto a floor: it falls, lands on an end,
# tips over and rests flat (centre at one radius, E_p = m g r = 2.11e-4 J/m).
talus:
  run:
    end_time: 0.6
    snapshot_every: 0.0
    progress_every: 0.0
  scene:
    kind: bodies
    bodies:
      grain:
        position: [0.0, 0.05]
        angle: 30.0
        disks: 3
        radius: 0.001075
    walls:
      floor:
        a: [-0.1, 0.0]
        b: [0.1, 0.0]
