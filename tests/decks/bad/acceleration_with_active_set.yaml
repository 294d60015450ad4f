# fault: two solver options that do not combine: momentum moves every body, so the active set would sweep them all
# expect: key 'nscd/acceleration': nesterov does not combine with nscd/active_set: true \(set one of them off\)
talus:
  nscd:
    acceleration: nesterov
    active_set: true
