# The extremes suite's dry column (tests/extremes/CMakeLists.txt): the tiny column of
# tests/decks_ok/tiny_column.yaml (about 60 grains, 3 cm wide, seed 5 flows), each test
# pushing one setting to its extreme with --set.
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
