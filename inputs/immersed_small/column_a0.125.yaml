# Immersed column at the reduced scale (L0 = 8 cm, about 12 grain lengths), H0/L0 = 0.125.
# The sample is made dry (identical to the dry deck's with the same seed) and released
# into water at rest; the tank spans the floor and one column width (several H0).
talus:
  run:
    title: 'immersed column, reduced scale, H0/L0 = 0.125'
    snapshot_every: 0.05
  nscd:
    dt: 2.0e-4
  column:
    width: 0.08
    aspect_ratio: 0.125
  fluid:
    density: 1000.0
    viscosity: 1.0e-3
    # One fluid step per 5 grain steps, as the a = 0.5 and 1 decks.
    dt: 1.0e-3
    solver: klu2
    nonlinear:
      tol: 1.0e-6
      max_iterations: 10
    mesh:
      type: rectangle
      size: [0.28, 0.08]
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
