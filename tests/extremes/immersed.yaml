# The extremes suite's immersed column: the tiny column of tests/decks_ok/tiny_immersed.yaml
# released in water for 0.25 s (the fluid settings are pushed to their extremes with --set).
talus:
  run:
    seed: 3
    series_every: 20
    snapshot_every: 0.0
    progress_every: 0.0
  nscd:
    dt: 2.0e-4
  column:
    width: 0.03
    aspect_ratio: 1.0
    settle_max_time: 0.3
    settle_ke: 1.0e-4
    rest_ke: 1.0e-4
    max_time: 0.25
    reuse_sample: false
  fluid:
    density: 1000.0
    viscosity: 1.0e-3
    dt: 2.0e-4
    solver: klu2
    nonlinear:
      tol: 1.0e-6
      max_iterations: 10
    mesh:
      type: rectangle
      size: [0.18, 0.06]
      h: 0.01
    bc:
      bottom:
        type: noslip
      left:
        type: noslip
      right:
        type: noslip
      top:
        type: pressure
        pressure: 0.0
