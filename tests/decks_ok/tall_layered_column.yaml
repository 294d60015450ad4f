# A column 3 cm wide and 1.2 m high (H0/L0 = 40, about 2,200 grains) made in 20 layers of
# 6 cm, as the a = 16 paper deck is made in 32 (inputs/dry/column_a16.yaml): high enough
# that the whole column's free settling after its last layer must carry the weight its
# lower layers never held (tests/prep_layers_release.py).
talus:
  run:
    seed: 1
    snapshot_every: 0.0
    progress_every: 0.0
    plot: false
  column:
    width: 0.03
    aspect_ratio: 40.0
    reuse_sample: false
    preparation_damping: 10.0
    layer_height: 0.06
    settle_max_time: 0.8
    layer_final_settle: 0.3
    layer_carry: all
    max_time: 0.001
