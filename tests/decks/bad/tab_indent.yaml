# fault: a tab in the indentation
# expect: not a valid YAML deck: error: Indentation characters beginning line 5 of parseYamlStream don't match those beginning line 4
talus:
  nscd:
	dt: 1.0e-4
