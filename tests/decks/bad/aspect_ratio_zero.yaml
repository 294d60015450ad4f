# fault: out of range: aspect ratio 0
# expect: key 'column/aspect_ratio': value 0 is out of range \[0\.01, 100\]
talus:
  column:
    aspect_ratio: 0
