# fault: a relaxation type Ifpack2 does not have
# expect: key 'fluid/ifpack2/relaxation: type': rejected by Ifpack2: Error, the value "Magic" is not recognized for the parameter "relaxation: type"
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    solver: belos
    preconditioner: RELAXATION
    ifpack2:
      "relaxation: type": "Magic"
