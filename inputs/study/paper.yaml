# The study of Coppin et al. (Phys. Rev. Fluids 8, 094303, 2023) as data: every run of its
# two groups, dry and immersed, at one scale and a number of seeds (docs/study.md).
#   talus study inputs/study/paper.yaml --scale reduced|paper [--seeds N] [--select ...]
# A run is a deck of `scales` (its {a} replaced by the aspect ratio) with the study's, its
# group's and its own overrides (run/seed, column/theta0). Dry and immersed runs of one seed
# share their sample: they are one job, the dry run first.
study:
  name: coppin2023
  seeds: 3
  # Checkpoints every 0.25 s of simulated time, so a stopped study resumes where it was;
  # no snapshots (the figures read each run's series and summary).
  set: 'run/checkpoint_every=0.25;run/snapshot_every=0;run/plot=false'
  scales:
    # L0 = 8 cm (about 12 grain lengths): the whole study in hours on a laptop.
    reduced:
      dry: '../dry_small/column_a{a}.yaml'
      immersed: '../immersed_small/column_a{a}.yaml'
    # L0 = 0.29 m (42 grain lengths), as the paper: up to 84,000 grains.
    paper:
      dry: '../dry/column_a{a}.yaml'
      immersed: '../immersed/column_a{a}.yaml'
  groups:
    # Section III: randomly oriented grains.
    random:
      aspect_ratios: [0.125, 0.25, 0.5, 1, 2, 4, 8, 16]
    # Section IV: grains laid at theta0 (degrees from the floor; theta0 < 0 leans on the
    # left wall).
    oriented:
      aspect_ratios: [0.5, 8]
      theta0: [-90, -60, -45, -30, 0, 30, 45, 60, 90]
      set: 'column/orientation=oriented'
