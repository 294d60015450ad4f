# fault: misspelt section: 'colum' for 'column'
# expect: key 'colum': unknown key. did you mean 'column'[?]
talus:
  colum:
    width: 0.2
