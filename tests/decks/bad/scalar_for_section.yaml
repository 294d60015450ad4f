# fault: a scalar where a section is expected
# expect: key 'nscd': expected a section \(a map of keys\)
talus:
  nscd: 1.0e-4
