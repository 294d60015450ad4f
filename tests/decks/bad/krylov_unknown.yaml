# fault: a Krylov method Belos does not have
# expect: key 'fluid/krylov': 'CONJUGATE' is not a Belos solver \(Belos has: GMRES, BLOCK GMRES, .*, BICGSTAB\)
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    solver: belos
    krylov: CONJUGATE
