name: unknown_key
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
obstacels:
  - id: box
    polygon: [[4, 3], [6, 3], [6, 5], [4, 5]]
starts:
  - id: s1
    at: [1, 1]
    headng: 90
goals:
  - id: g1
    at: [9, 7]
