# fault: a YAML anchor on a section
# expect: line 4: a YAML anchor, alias or tag \('&', '\*', '!'\): write every value out
talus:
  nscd: &solver
    dt: 1.0e-4
