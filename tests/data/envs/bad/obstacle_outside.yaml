name: obstacle_outside
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
obstacles:
  - id: in_the_car_park
    polygon: [[20, 20], [22, 20], [22, 22], [20, 22]]
starts:
  - id: s1
    at: [1, 1]
goals:
  - id: g1
    at: [9, 7]
