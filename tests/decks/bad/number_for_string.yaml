# fault: wrong type: a number where a string (enumeration) is expected
# expect: key 'scene/kind': expected a string
talus:
  scene:
    kind: 3
