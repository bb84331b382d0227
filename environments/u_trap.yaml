# The paper's U-shaped trap (Crisman 1993, section 4.6): "we are not focusing on
# singular conditions in the path planning (e.g. trapping in 'U' shaped obstacle
# on path to the goal.) ... our system inherently has a human in the loop, who
# can select a new intermediate target to move the robot away from the trap."
#
# An 18 x 16 m yard. A U of 0.4 m walls (pocket 4 m deep, 7.2 m wide) opens
# towards the west start; the beacon stands 5 m behind it. A 0.3 m slot in the
# U's back wall (narrower than the 0.5 m robot) lets the cameras see the beacon
# from the start, so "approach beacon" drives straight into the pocket. Markers
# at the arm tips and corners, and signs on the fences, are the intermediate
# targets an operator can use to get round. Origin at the yard's south-west
# corner, +x east.
name: u_trap
description: >-
  18 x 16 m yard with a U-shaped obstacle opening towards the start; the beacon
  behind it is visible through a 0.3 m slot, so approaching it directly drives
  into the pocket. Markers at the U's ends allow a way round.
boundary: [[0, 0], [18, 0], [18, 16], [0, 16]]
obstacles:
  # Upper arm and upper half of the back wall.
  - id: u_north
    polygon: [[5.0, 11.6], [9.0, 11.6], [9.0, 8.15], [9.4, 8.15], [9.4, 12.0], [5.0, 12.0]]
  # Lower arm and lower half of the back wall; the 0.3 m slot is y 7.85 to 8.15.
  - id: u_south
    polygon: [[5.0, 4.0], [9.4, 4.0], [9.4, 7.85], [9.0, 7.85], [9.0, 4.4], [5.0, 4.4]]
  - id: tool_shed
    polygon: [[14.0, 12.5], [17.0, 12.5], [17.0, 16.0], [14.0, 16.0]]
  - id: pallet_stack
    polygon: [[12.0, 2.0], [13.2, 2.0], [13.2, 3.2], [12.0, 3.2]]
landmarks:
  - id: beacon
    label: Radio beacon mast behind the U
    at: [14.5, 8.0]
  - id: slot_reflector
    label: Red reflector beside the slot, inside the U
    at: [9.0, 9.5]
    facing: 180
  - id: north_arm_marker
    label: Orange marker at the tip of the U's north arm
    at: [5.0, 11.8]
    facing: 180
  - id: south_arm_marker
    label: Orange marker at the tip of the U's south arm
    at: [5.0, 4.2]
    facing: 180
  - id: north_corner_marker
    label: Yellow marker at the U's north-east corner
    at: [9.4, 12.0]
  - id: south_corner_marker
    label: Yellow marker at the U's south-east corner
    at: [9.4, 4.0]
  - id: north_fence_sign
    label: Sign on the north fence
    at: [11.5, 16.0]
    facing: 270
  - id: south_fence_sign
    label: Sign on the south fence
    at: [10.0, 0.0]
    facing: 90
  - id: entrance_sign
    label: Yard entrance sign on the west fence
    at: [0.0, 13.0]
    facing: 0
  - id: shed_door_sign
    label: Sign on the tool shed door
    at: [14.0, 14.0]
    facing: 180
starts:
  - id: west                # facing the U's mouth; the beacon is in sight through the slot
    at: [1.5, 8.0]
    heading: 0
  - id: southwest
    at: [1.5, 1.5]
    heading: 45
  - id: east
    at: [16.5, 3.0]
    heading: 180
  - id: northeast
    at: [11.0, 14.5]
    heading: 270
goals:
  # Hard: behind the U. Direct approach from the west gets trapped in the
  # pocket; go round an arm first (within 1.25 m of the mast, any side).
  - id: behind_u
    at: [14.5, 8.0]
    radius: 1.25
  # Easy from the west: approach the reflector inside the pocket.
  - id: pocket
    at: [8.0, 9.5]
    radius: 0.75
  # Needs a way round the U from the west; one approach from the north-east.
  - id: shed_door
    at: [13.0, 14.0]
    radius: 0.9
  - id: south_fence
    at: [10.0, 1.0]
    radius: 0.9
