# Fluid at rest in a mesh read from a gmsh file (tests/decks/meshes/square.msh: two
# triangles, boundary groups floor and walls); the tests pass the file by --set.
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    gravity: [0.0, -9.81]
    dt: 0.01
    end_time: 0.02
    mesh:
      type: file
      file: square.msh
    bc:
      floor:
        type: noslip
      walls:
        type: noslip
