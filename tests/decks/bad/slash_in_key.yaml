# fault: a key path written as one key ('nscd/dt' at the top level); it is not where
# the solver reads nscd/dt, so it must be rejected rather than silently ignored
# expect: key 'nscd/dt': a key may not contain '/' \(nest sections instead\)
talus:
  nscd/dt: 0.5
