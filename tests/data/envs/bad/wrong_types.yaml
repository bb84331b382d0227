name: wrong_types
boundary: [[0, 0], [ten, 0], [10, 8], [0, 8]]
obstacles:
  id: box
  polygon: [[4, 3], [6, 3], [6, 5], [4, 5]]
starts:
  - id: s1
    at: [1, "1"]
goals:
  - id: g1
    at: [9, 7]
    radius: {value: 1}
