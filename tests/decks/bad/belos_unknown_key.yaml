# fault: a misspelt Belos parameter
# expect: key 'fluid/belos/Maximum Iteration': not a parameter of Belos GMRES
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    solver: belos
    belos:
      "Maximum Iteration": 100
