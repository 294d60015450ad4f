# Schafer & Turek (1996) case 2D-1: steady flow around a cylinder at Re = 20.
# Reference (FEATFLOW): C_D = 5.5795, C_L = 0.010619, dp = 0.11752.
talus:
  fluid:
    case: cylinder
    density: 1.0
    viscosity: 0.001
    steady: true
    solver: belos
    krylov: GMRES
    preconditioner: RILUK
    ifpack2:
      "fact: iluk level-of-fill": 2
    belos:
      "Convergence Tolerance": 1.0e-10
      "Maximum Iterations": 1000
      "Num Blocks": 300
    nonlinear:
      tol: 1.0e-10
    mesh:
      type: channel_cylinder
      size: [2.2, 0.41]
      h: 0.02
      cylinder_center: [0.2, 0.2]
      cylinder_radius: 0.05
      cylinder_h: 0.0025
      growth: 0.12
    bc:
      walls:
        type: noslip
      cylinder:
        type: noslip
      inlet:
        type: velocity
        profile: parabolic
        velocity: [0.3, 0.0]
      outlet:
        type: outflow
