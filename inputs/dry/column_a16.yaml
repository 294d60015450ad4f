# Dry column of randomly oriented elongated grains at the paper's scale
# (L0 = 0.29 m, d = 2.15 mm), H0/L0 = 16 (Coppin et al. 2023, section III).
talus:
  run:
    title: 'dry column, paper scale, H0/L0 = 16'
    snapshot_every: 0.05
    checkpoint_every: 0.5
  column:
    # Damped preparation (docs/numerics.md): a frictionless packing this tall rings under the
    # warm-started solve and is never at rest undamped (the a = 2-height proxy: E_k/(M g d)
    # 0.022 and 0.22 at the end of its deposit and frozen settling; with 10/s, 5e-6 and 4e-6).
    preparation_damping: 10.0
    # Made in 32 layers of L0/2 (docs/numerics.md, "In layers"): a stage solves about three
    # layers, not 84,000 grains at once (made at once, the sample projected to 8-10 h on one
    # core). Each layer's stage ends at rest or after 0.8 s: its disks land in about 0.4 s,
    # then the solver's jitter keeps a deposit above settle_ke to any limit.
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
