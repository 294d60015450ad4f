# fault: .inf for a number
# expect: key 'column/max_time': expected a
talus:
  column:
    max_time: .inf
