# A tiny dry column (about 60 grains) for determinism and restart tests. Seed 5: at 4 grain
# lengths wide some seeds jam (runout ~0 with either solver: seeds 2 and 3 of 1-6); this one flows.
talus:
  run:
    seed: 5
    series_every: 20
    snapshot_every: 0.0
    progress_every: 0.0
  nscd:
    dt: 2.0e-4
  column:
    width: 0.03
    aspect_ratio: 1.0
    settle_max_time: 0.3
    settle_ke: 1.0e-4
    rest_ke: 1.0e-4
    max_time: 0.4
    reuse_sample: false
