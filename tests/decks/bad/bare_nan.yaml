# fault: the bare word nan for a number
# expect: key 'physics/density': expected a number, got 'nan'
talus:
  physics:
    density: nan
