name: several_problems
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
obstacles:
  - id: tie
    polygon: [[3, 3], [6, 6], [6, 3], [3, 6]]
landmarks:
  - id: sign
    at: [5, 8]
    facing: north
starts:
  - id: s1
    at: [1, 1]
    colour: red
goals:
  - id: g1
    at: [9, 7]
    radius: -1
