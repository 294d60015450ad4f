# fault: a section for a Belos value
# expect: key 'fluid/belos/Num Blocks': expected a value, not a section
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    solver: belos
    belos:
      "Num Blocks":
        size: 30
