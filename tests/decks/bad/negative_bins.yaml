# fault: a negative number of bins
# expect: key 'column/profile_bins': value -3 is out of range \[4, 100000\]
talus:
  column:
    profile_bins: -3
