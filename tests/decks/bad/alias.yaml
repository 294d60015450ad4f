# fault: a YAML alias for a value
# expect: line 5: a YAML anchor, alias or tag \('&', '\*', '!'\): write every value out
talus:
  run:
    seed: *s
