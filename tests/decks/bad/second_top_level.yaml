# fault: a second top-level section beside talus: (a mis-indented section)
# expect: line 6 .'nscd:'. is outside the top-level 'talus:' section \(indent it\)
talus:
  run:
    seed: 3
nscd:
  dt: 1.0e-4
