# fault: out of range: negative time step
# expect: key 'nscd/dt': value -0.0001 is out of range \[1e-09, 1\]
talus:
  nscd:
    dt: -1.0e-4
