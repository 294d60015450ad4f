# fault: out of range integer: series every 0 steps
# expect: key 'run/series_every': value 0 is out of range \[1, 1e\+08\]
talus:
  run:
    series_every: 0
