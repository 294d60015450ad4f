# fault: wrong type: a quoted number is a string in YAML
# expect: key 'physics/density': expected a number, got '2500\.0'
talus:
  physics:
    density: '2500.0'
