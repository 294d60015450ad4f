# fault: a word for a Belos integer
# expect: key 'fluid/belos/Maximum Iterations': expected a int .Belos GMRES., got a string
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    solver: belos
    belos:
      "Maximum Iterations": fast
