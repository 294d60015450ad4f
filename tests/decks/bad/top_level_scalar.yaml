# fault: talus: given a scalar instead of a section
# expect: key 'talus': expected a section, got '1'
talus: 1
