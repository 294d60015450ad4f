# The default deck: a small dry collapse of elongated grains (H0/L0 = 2, L0 = 5 cm,
# a few hundred grains) that runs in about a minute on 2 cores and ends with figures.
talus:
  run:
    title: 'small dry column collapse, H0/L0 = 2'
    seed: 1
    snapshot_every: 0.05
    plot: true
  nscd:
    dt: 2.0e-4
  column:
    width: 0.05
    aspect_ratio: 2.0
    orientation: random
