# A column 8 cm wide (about 12 grain lengths), H0/L0 = 1, about 400 grains: wide enough
# for the paper's porosity and for the brick-wall (theta0 = 0) stability test.
talus:
  run:
    seed: 1
    snapshot_every: 0.0
    progress_every: 0.0
    plot: false
  nscd:
    dt: 2.0e-4
  column:
    width: 0.08
    aspect_ratio: 1.0
    reuse_sample: false
