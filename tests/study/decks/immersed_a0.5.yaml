# The tiny column of dry_a0.5.yaml (the same sample) released in water.
talus:
  run:
    series_every: 20
    snapshot_every: 0.0
    progress_every: 0.0
  nscd:
    dt: 2.0e-4
  column:
    width: 0.03
    aspect_ratio: 0.5
    settle_max_time: 0.3
    settle_ke: 1.0e-4
    rest_ke: 1.0e-4
    max_time: 0.6
  fluid:
    density: 1000.0
    viscosity: 1.0e-3
    dt: 1.0e-3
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
