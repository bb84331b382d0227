# A staircase corridor of three legs: each leg's end sign is seen only from
# the end of the leg before, so the goal needs exactly three approaches.
name: staircase
boundary: [[-1, -1], [7, -1], [7, 5], [13, 5], [13, 7], [5, 7], [5, 1], [-1, 1]]
landmarks:
  - {id: sign_1, label: First sign, at: [7, 0], facing: 180}
  - {id: sign_2, label: Second sign, at: [6, 7], facing: 270}
  - {id: sign_3, label: Third sign, at: [13, 6], facing: 180}
starts:
  - {id: foot, at: [0, 0], heading: 0}
goals:
  - {id: top, at: [12, 6], radius: 0.75}
