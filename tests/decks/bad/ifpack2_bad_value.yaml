# fault: a relaxation type Ifpack2 does not have
# expect: key 'fluid/ifpack2/relaxation: type': rejected by Ifpack2
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    solver: belos
    preconditioner: RELAXATION
    ifpack2:
      "relaxation: type": "Magic"
