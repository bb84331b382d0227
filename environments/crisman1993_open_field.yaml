# The paper's first experiment (Crisman 1993, section 4.5, Figure 6): the robot
# starts at the origin heading +x and approaches a stationary target at (10, 7);
# two obstacles sit near the straight line between them, so it must swerve.
# The rest of the field (a hedge, more markers, more starts and goals) makes the
# environment useful for the catalog question. Coordinates are the robot's
# start frame, metres; +x east, +y north.
name: crisman1993_open_field
description: >-
  Open field, 30 x 24 m, around the paper's first experiment: start at the
  origin heading +x, stationary target at (10, 7), two low obstacles near the
  straight line to it; plus a hedge that hides a marker and more markers.
boundary: [[-8, -10], [22, -10], [22, 14], [-8, 14]]
obstacles:
  # The paper's two obstacles, "placed close to the straight line path":
  # low crates (they block the robot, not the view; the paper's simulation is
  # 2-D and its target stays in sight). obstacle_1 lies left of the line
  # y = 0.7 x (its nearest corner 0.6 m from it, 4.5 m along), obstacle_2
  # right of it (1.05 m, 8 m along). Until the reproduction (issue 14) they
  # stood 0.17 m from the line and hid the target: the robot had to swerve
  # by 30 degree steps, so the head could not return to zero as in the
  # paper's Figure 5 (docs/paper-reproduction.md).
  - id: obstacle_1
    polygon: [[1.942, 3.072], [3.342, 3.072], [3.342, 4.272], [1.942, 4.272]]
    occludes: false
  - id: obstacle_2
    polygon: [[7.156, 2.528], [8.556, 2.528], [8.556, 3.728], [7.156, 3.728]]
    occludes: false
  # A 7 m hedge south-east of the origin; its marker faces east (away from the origin).
  - id: hedge
    polygon: [[13.0, -8.0], [13.6, -8.0], [13.6, -1.0], [13.0, -1.0]]
  - id: boulder
    polygon: [[-4.6, -6.4], [-3.4, -6.8], [-2.6, -5.9], [-3.1, -4.9], [-4.3, -5.0]]
  - id: woodpile
    polygon: [[15.0, 8.5], [17.5, 8.5], [17.5, 9.5], [15.0, 9.5]]
landmarks:
  - id: target
    label: Stationary target (paper Figure 6)
    at: [10, 7]
  - id: red_flag
    label: Red survey flag
    at: [0, 11]
  - id: trail_sign
    label: Trail sign on a post
    at: [4, -9]
    facing: 90
  - id: painted_boulder
    label: White-painted boulder
    at: [-4.0, -6.6]
  - id: hedge_post
    label: Orange post at the hedge's north-west corner
    at: [13.0, -1.0]
  - id: survey_tripod
    label: Survey tripod
    at: [-1.5, -3.5]
  - id: hedge_marker
    label: Yellow marker board on the hedge's east face
    at: [13.6, -4.5]
    facing: 0
  - id: traffic_cone
    label: Orange traffic cone
    at: [19, 3]
  - id: weather_mast
    label: Weather station mast
    at: [8, 12]
  - id: woodpile_sign
    label: Sign on the woodpile
    at: [16.25, 9.5]
    facing: 90
starts:
  - id: origin
    at: [0, 0]
    heading: 0
  - id: southwest
    at: [-6, -8]
    heading: 45
  - id: east_gate
    at: [20, -8]
    heading: 135
  - id: northwest
    at: [-6, 12]
    heading: -45
goals:
  # Easy: one approach of the target from the origin stops here, about 1 m
  # short of the target on the straight line ((9.18, 6.43)).
  - id: at_target
    at: [9.2, 6.45]
    radius: 0.75
  # Easy from the origin: within 1.25 m of the flag, from any side.
  - id: red_flag
    at: [0, 11]
    radius: 1.25
  # Hard: the marker faces away from the origin; get around the hedge first.
  - id: behind_hedge
    at: [14.6, -4.5]
    radius: 1.0
  # Hard: behind the woodpile, whose sign faces north, more than 15 m from every start.
  - id: woodpile_north
    at: [16.25, 10.5]
    radius: 1.0
