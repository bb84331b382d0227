name: bad_radius
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
starts:
  - id: s1
    at: [1, 1]
goals:
  - id: zero
    at: [5, 5]
    radius: 0
  - id: negative
    at: [6, 5]
    radius: -0.5
