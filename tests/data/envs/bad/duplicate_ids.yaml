name: duplicate_ids
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
landmarks:
  - id: sign
    at: [5, 8]
  - id: sign
    at: [5, 0]
starts:
  - id: s1
    at: [1, 1]
  - id: s1
    at: [2, 1]
goals:
  - id: g1
    at: [9, 7]
