name: duplicate_keys
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
starts:
  - id: s1
    at: [1, 1]
    at: [2, 2]
goals:
  - {id: g1, at: [9, 7], radius: 0.5, radius: 1}
boundary: [[0, 0], [20, 0], [20, 8], [0, 8]]
