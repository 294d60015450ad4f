# fault: a boundary condition on a group the rectangle mesh does not have (found by the fuzzer's runs)
# expect: key 'fluid/bc/lid': no boundary group of that name in the rectangle mesh \(have: bottom right top left\)
talus:
  scene:
    kind: fluid
  fluid:
    case: cavity
    bc:
      top:
        type: velocity
        velocity: [1.0, 0.0]
      lid:
        type: noslip
