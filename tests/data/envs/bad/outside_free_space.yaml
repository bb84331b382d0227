name: outside_free_space
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
obstacles:
  - id: box
    polygon: [[4, 3], [6, 3], [6, 5], [4, 5]]
landmarks:
  - id: on_the_wall
    at: [10, 4]
  - id: in_the_garden
    at: [12, 4]
  - id: inside_the_box
    at: [5, 4]
starts:
  - id: outdoors
    at: [-1, 1]
goals:
  - id: in_box
    at: [5, 4.5]
