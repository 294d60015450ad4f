# fault: a tab in the indentation
# expect: not a valid YAML deck
talus:
  nscd:
	dt: 1.0e-4
