# The paper's moving-target case (Crisman 1993, section 4.5, Figure 7): the same
# field and start as crisman1993_open_field, but the target moves on "a circular
# path with a changing radius", starting at (10, 7) and ending at (10.4, -4.75).
# Our reading: centre (10, 1), clockwise (away from the robot first, then back
# towards it), radius 6.0 m shrinking linearly to 5.76 m, over 18 s: an arc of
# about 18 m, i.e. about 1 m/s, well below the robot's 3 m/s. The target then
# stays at (10.4, -4.75). Unlike crisman1993_open_field, the area of the
# pursuit is clear: a direct `approach target` from the origin intercepts it.
name: crisman1993_moving_target
description: >-
  Open field, 30 x 24 m, with the paper's moving target: a spiral (circle of
  changing radius) from (10, 7) to (10.4, -4.75) at about 1 m/s, and a survey
  cart on a polyline; start at the origin heading +x; no obstacles in the way.
boundary: [[-8, -10], [22, -10], [22, 14], [-8, 14]]
obstacles:
  # No obstacles in the pursuit area: Figure 6's two obstacles near the
  # origin-(10, 7) line would hide the target as it turns south (obstacles
  # block sight in this 2-D world) and end the pursuit with target_lost.
  - id: boulder
    polygon: [[-4.6, -6.4], [-3.4, -6.8], [-2.6, -5.9], [-3.1, -4.9], [-4.3, -5.0]]
  - id: woodpile
    polygon: [[15.0, 8.5], [17.5, 8.5], [17.5, 9.5], [15.0, 9.5]]
  - id: picnic_shelter
    polygon: [[-8.0, 1.5], [-6.0, 1.5], [-6.0, 4.5], [-8.0, 4.5]]
landmarks:
  - id: target
    label: Moving target (paper Figure 7)
    at: [10, 7]
    motion: {type: spiral, center: [10, 1], end: [10.4, -4.75], duration_s: 18, direction: cw}
  # Second mover: leaves the north-west, drives east then south at 0.5 m/s
  # (26 m, 52 s) and stops south of the origin.
  - id: survey_cart
    label: Survey cart with an orange flag
    at: [-5, 10]
    motion: {type: polyline, path: [[5, 10], [5, -6]], speed: 0.5}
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
  - id: survey_tripod
    label: Survey tripod
    at: [-1.5, -3.5]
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
  - id: picnic_table_sign
    label: Sign on the picnic shelter
    at: [-6.0, 3.0]
    facing: 0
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
  # Intercept: stop within 1.5 m of where the target comes to rest (approach
  # stops about 1 m short of it, from whichever side the robot arrives). No
  # static landmark's approach ends here: only following the target does.
  - id: intercept
    at: [10.4, -4.75]
    radius: 1.5
  # Where the survey cart comes to rest, within 1.5 m.
  - id: cart_stop
    at: [5, -6]
    radius: 1.5
  - id: red_flag
    at: [0, 11]
    radius: 1.25
  # Hard: behind the woodpile, whose sign faces north.
  - id: woodpile_north
    at: [16.25, 10.5]
    radius: 1.0
