# fault: invalid YAML syntax: unbalanced brackets in a flow sequence
# expect: not a valid YAML deck: error: Parser failure at line 5 column 26 of parseYamlStream
talus:
  physics:
    gravity: [0.0, -9.81}
