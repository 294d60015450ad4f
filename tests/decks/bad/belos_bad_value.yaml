# fault: a Belos value its validator refuses
# expect: key 'fluid/belos/Orthogonalization': Belos GMRES rejects it: Invalid orthogonalization manager name: Valid names are .*
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    solver: belos
    belos:
      "Orthogonalization": "FOO"
