# A wall with a 0.3 m slit: the landmark is visible through it, but a robot of
# radius 0.25 m cannot pass.
name: slit
boundary: [[0, 0], [10, 0], [10, 6], [0, 6]]
obstacles:
  - {id: wall_south, polygon: [[5, 0], [5.2, 0], [5.2, 2.85], [5, 2.85]]}
  - {id: wall_north, polygon: [[5, 3.15], [5.2, 3.15], [5.2, 6], [5, 6]]}
landmarks:
  - {id: beacon, label: Beacon, at: [10, 3], facing: 180}
starts:
  - {id: west, at: [1, 3], heading: 0}
goals:
  - {id: east, at: [8.8, 3], radius: 0.75}
