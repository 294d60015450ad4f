# Dry column of randomly oriented elongated grains at the paper's scale
# (L0 = 0.29 m, d = 2.15 mm), H0/L0 = 16 (Coppin et al. 2023, section III).
talus:
  run:
    title: 'dry column, paper scale, H0/L0 = 16'
    snapshot_every: 0.05
    checkpoint_every: 0.5
  column:
    width: 0.29
    aspect_ratio: 16
