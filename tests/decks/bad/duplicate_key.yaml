# fault: a key given twice in one section
# expect: not a valid YAML deck: .*"dt" already exists
talus:
  nscd:
    dt: 1.0e-4
    dt: 2.0e-4
