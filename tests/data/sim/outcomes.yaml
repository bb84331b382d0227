# Test fixture for the episode outcomes. A 30 x 22 m yard with
# - a low 5 cm curb (stops the robot, not the view) across the line from the
#   west start to a beacon 12 m east,
# - a tall shed whose sign faces north, away from the west start,
# - a low U-shaped hedge, open to the west, with a mast behind it (seen over
#   the hedge from the trap_mouth start),
# - a post with a clear run from the west start.
name: sim_outcomes
description: Fixture - curb, shed, a low U trap and a clear post, for the episode outcomes
boundary: [[-5, -10], [25, -10], [25, 12], [-5, 12]]
obstacles:
  - id: curb
    polygon: [[6.0, -3.0], [6.05, -3.0], [6.05, 3.0], [6.0, 3.0]]
    occludes: false
  - id: shed
    polygon: [[-2.0, 4.0], [10.0, 4.0], [10.0, 6.0], [-2.0, 6.0]]
  - id: hedge_u       # 0.2 m walls, pocket 3 x 2.8 m
    polygon: [[14.0, -4.5], [17.2, -4.5], [17.2, -7.7], [14.0, -7.7], [14.0, -7.5], [17.0, -7.5], [17.0, -4.7], [14.0, -4.7]]
    occludes: false
landmarks:
  - id: beacon
    at: [12, 0]
  - id: shed_sign     # on the shed's north face
    at: [4, 6]
    facing: 90
  - id: mast
    at: [20, -6.1]
  - id: post
    at: [8, -6]
starts:
  - id: west
    at: [0, 0]
    heading: 0
  - id: trap_mouth
    at: [11, -6.1]
    heading: 0
goals:
  - id: post
    at: [8, -6]
    radius: 1.5
  - id: far_corner
    at: [22, 9]
    radius: 1.0
