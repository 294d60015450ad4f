# The column of wide_column.yaml (same sample) released in water.
talus:
  run:
    seed: 1
    snapshot_every: 0.0
    progress_every: 0.0
    plot: false
  nscd:
    dt: 2.0e-4
  column:
    width: 0.08
    aspect_ratio: 1.0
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
      size: [0.48, 0.12]
      h: 0.02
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
