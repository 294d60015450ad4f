# fault: an inner preconditioner Ifpack2 does not have
# expect: key 'fluid/ifpack2/schwarz: inner preconditioner name': Ifpack2 SCHWARZ rejects it: .*MAGIC"\.
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    solver: belos
    preconditioner: SCHWARZ
    ifpack2:
      "schwarz: inner preconditioner name": "MAGIC"
