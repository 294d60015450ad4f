# fault: a second top-level section beside talus: (a mis-indented section)
# expect: not a valid YAML deck: .*multiple top-level
talus:
  run:
    seed: 3
nscd:
  dt: 1.0e-4
