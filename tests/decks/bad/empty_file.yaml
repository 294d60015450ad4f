# fault: a deck with no content but this comment
# expect: no 'talus:' section .the file is blank or comments only.
