# A barrier between start and goal, open at its top end: only passing the
# barrier's end (pass_right) gets the robot where it can see the far sign.
name: barrier
boundary: [[0, 0], [12, 0], [12, 8], [0, 8]]
obstacles:
  - {id: barrier, polygon: [[6, 0], [6.2, 0], [6.2, 5.5], [6, 5.5]]}
landmarks:
  - {id: barrier_end, label: Barrier end, at: [6, 5.5]}
  - {id: far_sign, label: Far sign, at: [12, 2], facing: 180}
  - {id: poster, label: Poster, at: [0, 4], facing: 0}
starts:
  - {id: west, at: [2, 2], heading: 0}
goals:
  - {id: behind, at: [10.8, 2], radius: 0.75}
