# a title in UTF-8: still not ASCII
talus:
  run:
    title: café
