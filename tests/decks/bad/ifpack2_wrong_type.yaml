# fault: a fraction for an Ifpack2 integer
# expect: key 'fluid/ifpack2/fact: iluk level-of-fill': expected a int .Ifpack2., got a double
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    solver: belos
    ifpack2:
      "fact: iluk level-of-fill": 1.5
