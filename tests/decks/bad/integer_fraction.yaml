# fault: an integer key given 1.5
# expect: key 'nscd/max_iterations': expected an integer
talus:
  nscd:
    max_iterations: 1.5
