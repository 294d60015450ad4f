# A study of the shape of inputs/study/paper.yaml on tiny columns (tests/study/campaign.py).
study:
  name: tiny
  seeds: 1
  set: 'run/checkpoint_every=0.02;run/plot=false'
  scales:
    reduced:
      dry: 'decks/dry_a{a}.yaml'
      immersed: 'decks/immersed_a{a}.yaml'
  groups:
    random:
      aspect_ratios: [0.5, 1]
    oriented:
      aspect_ratios: [1]
      theta0: [0, 90]
      set: 'column/orientation=oriented'
