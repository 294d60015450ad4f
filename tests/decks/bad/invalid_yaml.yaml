# fault: invalid YAML syntax: unbalanced brackets in a flow sequence
# expect: not a valid YAML deck
talus:
  physics:
    gravity: [0.0, -9.81}
