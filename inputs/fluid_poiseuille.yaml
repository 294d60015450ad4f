# Plane Poiseuille flow driven by a pressure difference: u = G y (H - y) / (2 mu).
# G = 8 / 4 = 2, mu = 1, H = 1: u_max = 0.25. Nodal error 8.8e-5 u_max (P1 stabilisation
# misses the viscous term of the strong residual: O(h^2), see docs/fluid.md).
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
      right:
        type: pressure
        pressure: 0.0
