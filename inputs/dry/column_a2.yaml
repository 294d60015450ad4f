# Dry column of randomly oriented elongated grains at the paper's scale
# (L0 = 0.29 m, d = 2.15 mm), H0/L0 = 2 (Coppin et al. 2023, section III).
talus:
  run:
    title: 'dry column, paper scale, H0/L0 = 2'
    snapshot_every: 0.05
    checkpoint_every: 0.5
  column:
    # Damped preparation (docs/numerics.md): a frictionless packing this tall rings under the
    # warm-started solve and is never at rest undamped (the a = 2-height proxy: E_k/(M g d)
    # 0.022 and 0.22 at the end of its deposit and frozen settling; with 10/s, 5e-6 and 4e-6).
    preparation_damping: 10.0
    width: 0.29
    aspect_ratio: 2
