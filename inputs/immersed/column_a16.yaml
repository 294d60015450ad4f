# Immersed column at the paper's scale (L0 = 0.29 m), H0/L0 = 16; a graded tank:
# cells of 0.032 m (about 4.7 grain lengths, as the paper) near the column, 0.1 m far from it.
# The sample is made dry (identical to the dry deck's with the same seed) and released
# into water at rest; the tank spans the floor and 1.5 H0.
talus:
  run:
    title: 'immersed column, paper scale, H0/L0 = 16'
    snapshot_every: 0.05
    checkpoint_every: 0.5
  nscd:
    dt: 2.0e-4
  column:
    # The immersed front creeps long after the dry one stops: the a = 2 column was still
    # creeping at 10 s (20 tau with g*; the a = 1 one stopped at 7.1 s), so 30 s.
    max_time: 30.0
    # Damped preparation (docs/numerics.md): a frictionless packing this tall rings under the
    # warm-started solve and is never at rest undamped (the a = 2-height proxy: E_k/(M g d)
    # 0.022 and 0.22 at the end of its deposit and frozen settling; with 10/s, 5e-6 and 4e-6).
    preparation_damping: 10.0
    # The sample is made at the dry decks' step (nscd/dt 1e-4), so a dry and an immersed run
    # of one seed start from the identical column (the sample key holds the preparation's step).
    preparation_dt: 1.0e-4
    # Made in layers, as the dry deck's (inputs/dry/column_a16.yaml).
    layer_height: 0.145
    settle_max_time: 0.8
    # The whole column then settles at most 0.3 s to layer_final_tol (a 2 m column 0.05 m wide
    # in 20 layers: at rest, E_k/(M g d) 2e-5, after 0.3 s; to nscd/tol it still crept after 1 s).
    layer_final_settle: 0.3
    # Every layer's rebuild starts from the carried contact forces: the quieter release
    # (docs/numerics.md, "In layers").
    layer_carry: all
    width: 0.29
    aspect_ratio: 16
  fluid:
    density: 1000.0
    viscosity: 1.0e-3
    # One fluid step per grain step: at this scale one per 2 grain steps blew up 0.02 s after
    # the release of the a = 1 column and one per 5 injected 4 % of E_p(0) by 0.02 s
    # (docs/coupling.md "Fluid step"); the reduced-scale decks take one per 5.
    dt: 2.0e-4
    # Belos preconditioned by a KLU2 factorisation kept for 20 time steps (fluid/direct/lag):
    # on the 1,781-node reduced-scale a = 4 tank 0.58x the step of the direct solve with
    # kept pivots and 0.24x that of Belos + RILUK(1), 3 GMRES iterations a solve
    # (docs/coupling.md "Fluid cost at scale").
    solver: belos
    preconditioner: KLU2
    nonlinear:
      tol: 1.0e-6
      max_iterations: 10
    mesh:
      type: rectangle
      size: [14.79, 6.96]
      h: 0.032
      # Fine along the floor to L0 (1 + 2a), past the dry runouts at this scale (1.85 L0 at
      # a = 1, 4.13 L0 at a = 2, docs/sweep.md; immersed ones run out less), and up to 1.2 H0;
      # the size grows to h_far over one column width beyond that.
      h_far: 0.1
      fine_box: [0, 0, 9.57, 5.568]
      grow_length: 0.29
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
