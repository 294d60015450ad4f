# a title in Latin-1, not UTF-8
talus:
  run:
    title: café
