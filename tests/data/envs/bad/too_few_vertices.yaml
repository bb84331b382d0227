name: too_few_vertices
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
obstacles:
  - id: stick
    polygon: [[4, 3], [6, 3]]
starts:
  - id: s1
    at: [1, 1]
goals:
  - id: g1
    at: [9, 7]
