# fault: a deck with no content but this comment
# expect: not a valid YAML deck
