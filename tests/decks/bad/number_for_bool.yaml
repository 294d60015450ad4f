# fault: wrong type: a number where a boolean is expected
# expect: key 'nscd/warm_start': expected a boolean \(true/false\)
talus:
  nscd:
    warm_start: 1
