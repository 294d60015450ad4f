# fault: .inf for a number
# expect: key 'column/max_time': expected a number, got '\.inf'
talus:
  column:
    max_time: .inf
