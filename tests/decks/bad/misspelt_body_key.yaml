# fault: misspelt key inside a named body: 'postion'
# expect: key 'scene/bodies/b/postion': unknown key. did you mean 'scene/bodies/b/position'[?]
talus:
  scene:
    kind: bodies
    bodies:
      b:
        postion: [0.0, 0.1]
