# fault: .inf inside a list of numbers (Teuchos cannot even read -.inf)
# expect: key 'physics/gravity': expected a list of numbers \[a, b, \.\.\.\]
talus:
  physics:
    gravity: [0.0, .inf]
