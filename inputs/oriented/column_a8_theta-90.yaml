# Column of grains oriented at theta0 = -90 degrees, H0/L0 = 8, paper scale
# (Coppin et al. 2023, section IV). theta0 < 0 leans on the left wall.
talus:
  run:
    title: 'oriented column, theta0 = -90, H0/L0 = 8'
    snapshot_every: 0.05
    checkpoint_every: 0.5
  column:
    width: 0.29
    aspect_ratio: 8
    orientation: oriented
    theta0: -90.0
