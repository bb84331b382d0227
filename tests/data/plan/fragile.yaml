# One approach (the pillar) stops at the edge of the goal disc: it reaches the
# goal without noise, but seldom with it. Two approaches (the pillar, then the
# low sign, hidden from the start behind a block) stop near its centre.
name: fragile
boundary: [[0, 0], [10, 0], [10, 6], [0, 6]]
obstacles:
  - {id: pillar, polygon: [[8, 2.5], [8.6, 2.5], [8.6, 3.5], [8, 3.5]]}
  - {id: upper_block, polygon: [[5.5, 3.9], [7.5, 3.9], [7.5, 5.0], [5.5, 5.0]]}
  - {id: lower_block, polygon: [[5.0, 0.8], [6.6, 0.8], [6.6, 1.9], [5.0, 1.9]]}
  - {id: post, polygon: [[6.7, 0.7], [7.3, 0.7], [7.3, 1.2], [6.7, 1.2]]}
landmarks:
  - {id: pillar_sign, label: Pillar sign, at: [8, 3], facing: 180}
  - {id: low_sign, label: Low sign, at: [7, 1.2], facing: 90}
starts:
  - {id: west, at: [1, 3], heading: 0}
goals:
  - {id: spot, at: [7, 2.2], radius: 0.45}
