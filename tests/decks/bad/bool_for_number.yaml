# fault: wrong type: a boolean where a number is expected
# expect: key 'column/width': expected a number
talus:
  column:
    width: true
