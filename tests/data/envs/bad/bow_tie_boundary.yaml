name: bow_tie_boundary
boundary: [[0, 0], [10, 8], [10, 0], [0, 8]]
starts:
  - id: s1
    at: [5, 2]
goals:
  - id: g1
    at: [5, 6]
