# Immersed column at the paper's scale (L0 = 0.29 m), H0/L0 = 4; cells of about 4.7 grain lengths.
# The sample is made dry (identical to the dry deck's with the same seed) and released
# into water at rest; the tank spans the floor and 1.5 H0.
talus:
  run:
    title: 'immersed column, paper scale, H0/L0 = 4'
    snapshot_every: 0.05
  nscd:
    dt: 2.0e-4
  column:
    width: 0.29
    aspect_ratio: 4
  fluid:
    density: 1000.0
    viscosity: 1.0e-3
    dt: 2.0e-4
    solver: belos
    nonlinear:
      tol: 1.0e-6
      max_iterations: 10
    mesh:
      type: rectangle
      size: [4.35, 1.74]
      h: 0.032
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
