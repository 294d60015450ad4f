# Plane Poiseuille flow driven by a pressure difference: u = G y (H - y) / (2 mu).
# G = 8 / 4 = 2, mu = 1, H = 1: u_max = 0.25. With orthogonal subscales the
# stabilisation vanishes (r_M = grad p is constant, equal to its projection): the nodal
# values are exact to solver tolerance (3e-14 u_max). Without (projection: none) the
# P1 stabilisation misses the viscous term of r_M: 8.8e-5 u_max, O(h^2), see docs/fluid.md.
talus:
  scene:
    kind: fluid
  fluid:
    case: poiseuille
    density: 1.0
    viscosity: 1.0
    steady: true
    solver: klu2
    nonlinear:
      tol: 1.0e-10
      max_iterations: 60  # the lagged projection converges linearly: 32 iterations
    stabilization:
      projection: orthogonal
    mesh:
      type: rectangle
      size: [4.0, 1.0]
      structured: true
      cells: [32, 8]
      arrangement: Left
    bc:
      bottom:
        type: noslip
      top:
        type: noslip
      left:
        type: pressure
        pressure: 8.0
        backflow: 0.0  # a pressure-driven inlet: its inflow is the flow, not a backflow
      right:
        type: pressure
        pressure: 0.0
