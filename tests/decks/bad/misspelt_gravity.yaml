# fault: misspelt key: physics/gravity written 'gravty'
# expect: key 'physics/gravty': unknown key. did you mean 'physics/gravity'[?]
talus:
  physics:
    gravty: [0.0, -9.81]
