# An L-shaped corridor: the goal is around the corner, hidden from the start.
name: l_corridor
boundary: [[0, 0], [12, 0], [12, 12], [10, 12], [10, 2], [0, 2]]
landmarks:
  - {id: corner_sign, label: Corner sign, at: [12, 1], facing: 180}
  - {id: end_sign, label: End sign, at: [11, 12], facing: 270}
starts:
  - {id: west, at: [1, 1], heading: 0}
goals:
  - {id: north_end, at: [11, 10.8], radius: 0.75}
