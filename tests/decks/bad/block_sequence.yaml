# fault: a list written as a block sequence
# expect: line 6: a block sequence .'- item'.: write a list as \[a, b\]
talus:
  physics:
    gravity:
      - 0.0
      - -9.81
