name: obstacle_crossing
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
obstacles:
  - id: through_the_wall
    polygon: [[8, 3], [12, 3], [12, 4], [8, 4]]
  - id: against_the_wall
    polygon: [[8, 5], [10, 5], [10, 6], [8, 6]]
starts:
  - id: s1
    at: [1, 1]
goals:
  - id: g1
    at: [9, 7]
