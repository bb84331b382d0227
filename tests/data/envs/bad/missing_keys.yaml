name: missing_keys
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
obstacles:
  - id: box
landmarks:
  - label: no id and no position
starts:
  - id: s1
    heading: 0
