# fault: wrong type: a word that is not a boolean
# expect: key 'run/plot': expected a boolean \(true/false\)
talus:
  run:
    plot: maybe
