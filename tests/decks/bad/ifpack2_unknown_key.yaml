# fault: a misspelt Ifpack2 parameter
# expect: key 'fluid/ifpack2/fact: iluk level-of-fil': not a parameter of Ifpack2
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    solver: belos
    ifpack2:
      "fact: iluk level-of-fil": 1
