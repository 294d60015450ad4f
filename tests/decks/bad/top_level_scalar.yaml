# fault: talus: given a scalar instead of a section
# expect: (not a valid YAML deck|key 'talus')
talus: 1
