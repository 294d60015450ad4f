# fault: the refreshed pore response without the refreshed drag it extends
# expect: key 'fluid/grain_pressure': 'refreshed' refreshes the drag too: it needs fluid/grain_drag: refreshed, not held
talus:
  scene:
    kind: fluid
  fluid:
    case: rest
    grain_drag: held
    grain_pressure: refreshed
