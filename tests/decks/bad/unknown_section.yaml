# fault: unknown top-level section 'output'
# expect: key 'output': unknown key
talus:
  output:
    dir: out/x
