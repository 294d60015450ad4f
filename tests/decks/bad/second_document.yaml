# fault: a second YAML document after the deck
# expect: line 6: a second YAML document .'---'.: a deck is one document
talus:
  run:
    seed: 3
---
talus:
  run:
    seed: 4
