# fault: out of range integer: series every 0 steps
# expect: key 'run/series_every': value 0 is out of range
talus:
  run:
    series_every: 0
