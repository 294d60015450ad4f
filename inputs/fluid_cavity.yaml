# Lid-driven cavity, Re = 100 (rho U L / eta with U = L = 1); compare with Ghia et al. (1982).
# For Re = 1000: --set fluid/viscosity=0.001 --set fluid/mesh/grading=0.1
#   --set fluid/nonlinear/pseudo_dt=0.2 --set fluid/nonlinear/max_iterations=80
talus:
  scene:
    kind: fluid
  fluid:
    case: cavity
    density: 1.0
    viscosity: 0.01
    steady: true
    solver: klu2
    nonlinear:
      tol: 1.0e-10
      max_iterations: 60
    mesh:
      type: rectangle
      structured: true
      cells: [64, 64]
    bc:
      top:
        type: velocity
        velocity: [1.0, 0.0]
      bottom:
        type: noslip
      left:
        type: noslip
      right:
        type: noslip
    pressure_pin:
      point: [0.5, 0.0]
