name: no_room
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
starts:
  - id: wedged
    at: [0.1, 4]
goals:
  - id: g1
    at: [9, 7]
  - id: tight
    at: [9.9, 7.9]
