# Kovasznay flow at Re = 40 on [-0.5, 1] x [-0.5, 1.5], exact velocity on the boundary.
talus:
  scene:
    kind: fluid
  fluid:
    case: kovasznay
    density: 1.0
    viscosity: 0.025
    steady: true
    solver: klu2
    nonlinear:
      tol: 1.0e-10
    mesh:
      type: rectangle
      origin: [-0.5, -0.5]
      size: [1.5, 2.0]
      structured: true
      cells: [48, 64]
    bc:
      bottom:
        type: velocity
        profile: kovasznay
      right:
        type: velocity
        profile: kovasznay
      top:
        type: velocity
        profile: kovasznay
      left:
        type: velocity
        profile: kovasznay
    pressure_pin:
      point: [1.0, 0.5]
