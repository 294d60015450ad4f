# fault: a section where a scalar is expected
# expect: key 'nscd/dt': expected a number, got a section
talus:
  nscd:
    dt:
      value: 1.0e-4
