# Water at rest in a closed box under gravity with a non-uniform porosity field
# 0.6 + 0.3 sin(2 pi x) cos(2 pi y): no spurious currents, hydrostatic pressure.
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    density: 1000.0
    viscosity: 0.001
    gravity: [0.0, -9.81]
    pressure_form: phase
    dt: 0.01
    end_time: 0.05
    solver: belos
    belos:
      "Convergence Tolerance": 1.0e-12
    mesh:
      type: rectangle
      h: 0.05
    bc:
      bottom:
        type: noslip
      top:
        type: slip
      left:
        type: noslip
      right:
        type: noslip
    porosity:
      base: 0.6
      amplitude: 0.3
      wavelength: 1.0
