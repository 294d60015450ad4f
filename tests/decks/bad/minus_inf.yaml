# fault: -.inf for a number (Teuchos cannot parse it)
# expect: key 'nscd/dt': expected a finite number, got '-.inf' .line 5.
talus:
  nscd:
    dt: -.inf
