# fault: a YAML alias for a value
# expect: line 5: a YAML anchor, alias or tag
talus:
  run:
    seed: *s
