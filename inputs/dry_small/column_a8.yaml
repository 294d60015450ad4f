# Dry column at a reduced scale that runs in minutes on 2 cores
# (L0 = 8 cm, about 12 grain lengths), H0/L0 = 8.
talus:
  run:
    title: 'dry column, reduced scale, H0/L0 = 8'
    snapshot_every: 0.05
  nscd:
    dt: 2.0e-4
  column:
    width: 0.08
    aspect_ratio: 8
