# Immersed column at the reduced scale (L0 = 8 cm, about 12 grain lengths), H0/L0 = 4.
# The sample is made dry (identical to the dry deck's with the same seed) and released
# into water at rest; the tank spans the floor and 1.5 H0.
talus:
  run:
    title: 'immersed column, reduced scale, H0/L0 = 4'
    snapshot_every: 0.05
  nscd:
    dt: 2.0e-4
  column:
    width: 0.08
    aspect_ratio: 4
  fluid:
    density: 1000.0
    viscosity: 1.0e-3
    # One fluid step per grain step: one per 5 (the a <= 1 decks) blew up 0.07 s after the
    # release of this column, seed 1 (docs/coupling.md "Fluid step").
    dt: 2.0e-4
    # Belos preconditioned by a KLU2 factorisation kept for 20 steps (fluid/direct/lag): on
    # this 1,781-node tank 0.30x the step of a fresh KLU2 factorisation every step (the
    # solver of the runs in docs/sweep.md) and 0.24x that of Belos + RILUK(1).
    solver: belos
    preconditioner: KLU2
    nonlinear:
      tol: 1.0e-6
      max_iterations: 10
    mesh:
      type: rectangle
      size: [1.2, 0.48]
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
