# The start is in a closet whose only landmark faces away from it.
name: closet
boundary: [[0, 0], [10, 0], [10, 6], [0, 6]]
obstacles:
  - {id: closet_wall, polygon: [[2, 0], [2.2, 0], [2.2, 4], [2, 4]]}
landmarks:
  - {id: sign, label: Sign, at: [2.2, 2], facing: 0}
starts:
  - {id: closet, at: [1, 1], heading: 90}
goals:
  - {id: room, at: [6, 3], radius: 0.75}
