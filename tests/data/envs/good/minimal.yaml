# A valid environment: a 10 x 8 m room with one box.
name: minimal
description: Test fixture, the smallest valid room
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
obstacles:
  - id: box
    polygon: [[4, 3], [6, 3], [6, 5], [4, 5]]
landmarks:
  - id: exit_sign
    label: Exit sign on the north wall
    at: [5, 8]          # on the boundary wall: allowed
    facing: 270
  - id: box_corner
    at: [6, 5]          # on an obstacle corner: allowed
  - id: box_face
    at: [4, 4]          # on an obstacle edge: allowed
starts:
  - id: door
    at: [1, 1]
    heading: 90
goals:
  - id: corner
    at: [9, 7]
    radius: 0.5
