# Schafer & Turek (1996) case 2D-1: steady flow around a cylinder at Re = 20.
# Reference (FEATFLOW): C_D = 5.5795, C_L = 0.010619, dp = 0.11752.
# Measured with this deck (39,246 nodes): C_D 5.5787, C_L 0.01060, dp 0.11720.
talus:
  scene:
    kind: fluid
  fluid:
    case: cylinder
    density: 1.0
    viscosity: 0.001
    steady: true
    # Direct solver (about 20 s on one core). Krylov instead:
    #   --set fluid/solver=belos --set fluid/preconditioner=RILUK
    solver: klu2
    nonlinear:
      tol: 1.0e-7
    mesh:
      type: channel_cylinder
      size: [2.2, 0.41]
      h: 0.006
      cylinder_center: [0.2, 0.2]
      cylinder_radius: 0.05
      cylinder_h: 0.001
      growth: 0.04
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
