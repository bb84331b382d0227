# Test fixture: the paper's first result without obstacles (a large empty
# room), so the joint dynamics alone shape the path.
name: sim_empty_field
description: Fixture - stationary target at (10, 7), no obstacles
boundary: [[-10, -10], [25, -10], [25, 20], [-10, 20]]
landmarks:
  - id: target
    at: [10, 7]
starts:
  - id: origin
    at: [0, 0]
    heading: 0
goals:
  - id: at_target
    at: [10, 7]
    radius: 1.5
