# fault: out of range: negative time step
# expect: key 'nscd/dt': value -0.0001 is out of range
talus:
  nscd:
    dt: -1.0e-4
