# fault: truncated key name: 'aspect' for column/aspect_ratio
# expect: key 'column/aspect': unknown key. did you mean 'column/aspect_ratio'[?]
talus:
  column:
    aspect: 2.0
