# Immersed column at the reduced scale (L0 = 8 cm, about 12 grain lengths), H0/L0 = 16.
# The sample is made dry (identical to the dry deck's with the same seed) and released
# into water at rest; the tank spans the floor and 1.5 H0, graded as the paper-scale
# decks: cells of 0.032 m (4.7 grain lengths, the paper's) near the column and its deposit,
# growing to 0.064 m beyond. Cells of 0.02 m (3 grain lengths, as the shorter reduced decks)
# blew up the a = 8 column 0.009-0.017 s after the release, graded or uniform (a grain at
# 150-350 m/s after the NSCD iterations grew from 10 to 10^4 a step); 0.032 m runs stably
# (docs/study/README.md).
talus:
  run:
    title: 'immersed column, reduced scale, H0/L0 = 16'
    snapshot_every: 0.05
  nscd:
    dt: 2.0e-4
  column:
    width: 0.08
    aspect_ratio: 16
    # The immersed front creeps long after the dry one stops (the paper-scale decks: 30 s).
    max_time: 30.0
  fluid:
    density: 1000.0
    viscosity: 1.0e-3
    # One fluid step per grain step, as the a = 2 and 4 decks.
    dt: 2.0e-4
    solver: belos
    preconditioner: KLU2
    nonlinear:
      tol: 1.0e-6
      max_iterations: 10
    mesh:
      type: rectangle
      size: [4.08, 1.92]
      h: 0.032
      # Fine over L0 (1 + 2a) along the floor and up to 1.2 H0.
      h_far: 0.064
      fine_box: [0, 0, 2.64, 1.536]
      grow_length: 0.08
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
