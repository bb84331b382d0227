name: zero_area
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
obstacles:
  - id: flat
    polygon: [[2, 2], [4, 3], [6, 4], [8, 5]]
starts:
  - id: s1
    at: [1, 1]
goals:
  - id: g1
    at: [9, 7]
