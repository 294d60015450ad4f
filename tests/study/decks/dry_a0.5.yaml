# A tiny dry column (4 grain lengths wide) for the campaign tests: seconds a run.
talus:
  run:
    series_every: 20
    snapshot_every: 0.0
    progress_every: 0.0
  nscd:
    dt: 2.0e-4
  column:
    width: 0.03
    aspect_ratio: 0.5
    settle_max_time: 0.3
    settle_ke: 1.0e-4
    rest_ke: 1.0e-4
    max_time: 0.4
