# fault: out of range: friction coefficient above 100
# expect: key 'physics/friction_grain': value 150 is out of range \[0, 100\]
talus:
  physics:
    friction_grain: 150
