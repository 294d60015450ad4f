# Dry column at a reduced scale that runs in minutes on 2 cores
# (L0 = 4 cm, about 6 grain lengths), H0/L0 = 16.
talus:
  run:
    title: 'dry column, reduced scale, H0/L0 = 16'
    snapshot_every: 0.05
  nscd:
    dt: 2.0e-4
  column:
    width: 0.04
    aspect_ratio: 16
