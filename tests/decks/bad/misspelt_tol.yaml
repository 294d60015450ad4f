# fault: misspelt key: nscd/tol written 'tolerance'; the nearest key must be suggested
# expect: key 'nscd/tolerance': unknown key. did you mean 'nscd/tol'[?]
talus:
  nscd:
    tolerance: 1.0e-6
