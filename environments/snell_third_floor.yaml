# Third-floor corridors of Northeastern's Snell Engineering Center, as the paper
# describes them (Crisman 1993, section 5, Figures 8 and 9). The paper gives no
# plan, so the dimensions are ours: corridors 2.4 m wide (the office wing 2.0 m),
# walls between spaces 0.2 m. Origin at the west end of the first corridor's
# south wall, +x east along it, +y north.
#
#   first corridor   x 0..40,     y 0..2.4    (elevators off its south side at x 25.5..28.5)
#   second corridor  x 37.6..40,  y 2.4..17.5 (turns left, north, at the end; ends at the Snell-Dana door)
#   office wing      x 32.4..34.4, y -6..0    (branches right, south), then east: y -6..-4, x 32.4..44
#   office           x 36..41,    y -11..-6.2 (door 1.2 m in its north wall at x 37.4..38.6)
#
# The paper's routes, from just outside the elevators (start `elevators`):
#   Figure 8: approach vending_machine_sign, doorknob, door_sign -> goal snell_dana_doorway.
#     (The door sign is ~17 m from the vending-machine stop, beyond a 15 m
#     tracking range, hence the doorknob in between.)
#   Figure 9: approach fire_alarm_1 (left wall, near the end of the first corridor),
#     office_door_sign (at the end of the office wing: rounds the corner),
#     fire_alarm_2 (around the second corner, across from the office door),
#     office_poster (seen through the office door) -> goal office.
# Each landmark of a route is in sight (clear line, facing side, < 15 m) from
# where the approach of the previous one stops, about 1 m in front of it.
name: snell_third_floor
description: >-
  Snell Engineering third floor (paper Figures 8 and 9): a 40 m corridor from
  the elevators past a vending machine, a second corridor to the Snell-Dana
  doorway, an office wing with fire alarms and an office with a poster.
boundary:
  - [0, 0]            # first corridor, south wall
  - [25.5, 0]         # elevator vestibule, 3 x 1.6 m
  - [25.5, -1.6]
  - [28.5, -1.6]
  - [28.5, 0]
  - [32.4, 0]         # office wing, west wall
  - [32.4, -6.0]      # office wing, south wall (the office door sign is on it)
  - [37.4, -6.0]      # office door, 1.2 m (a wide lab-office door), through a 0.2 m wall
  - [37.4, -6.2]
  - [36.0, -6.2]      # office, 5 x 4.8 m
  - [36.0, -11.0]
  - [41.0, -11.0]
  - [41.0, -6.2]
  - [38.6, -6.2]
  - [38.6, -6.0]
  - [44.0, -6.0]      # office wing, east end (stairs)
  - [44.0, -4.0]
  - [34.4, -4.0]      # office wing, north wall
  - [34.4, 0]
  - [40.0, 0]         # end of the first corridor
  - [40.0, 17.5]      # second corridor, east wall
  - [37.6, 17.5]      # the Snell-Dana door
  - [37.6, 2.4]       # second corridor, west wall
  - [0, 2.4]          # first corridor, north wall
obstacles:
  - id: vending_machine     # against the end wall of the first corridor
    polygon: [[39.2, 0.15], [40.0, 0.15], [40.0, 1.05], [39.2, 1.05]]
  - id: water_fountain      # leaves 2.05 m of corridor
    polygon: [[12.0, 2.05], [12.6, 2.05], [12.6, 2.4], [12.0, 2.4]]
  - id: recycling_bins
    polygon: [[19.0, 0.0], [20.2, 0.0], [20.2, 0.45], [19.0, 0.45]]
  - id: office_bookcase
    polygon: [[36.0, -10.5], [36.4, -10.5], [36.4, -7.0], [36.0, -7.0]]
  - id: office_desk
    polygon: [[40.2, -9.5], [41.0, -9.5], [41.0, -7.5], [40.2, -7.5]]
landmarks:
  - id: vending_machine_sign
    label: Vending machine sign
    at: [39.2, 0.6]
    facing: 180
  - id: doorknob
    label: Doorknob on the door at the start of the second corridor
    at: [40.0, 4.6]
    facing: 180
  - id: door_sign
    label: Sign on the Snell-Dana door
    at: [38.8, 17.5]
    facing: 270
  - id: fire_alarm_1
    label: Fire alarm pull station, first corridor (left wall)
    at: [33.4, 2.4]
    facing: 270
  - id: office_door_sign
    label: Room 340 door sign, end of the office wing
    at: [33.4, -6.0]
    facing: 90
  - id: fire_alarm_2
    label: Fire alarm pull station, office wing
    at: [38.8, -4.0]
    facing: 270
  - id: office_poster
    label: Conference poster in office 345
    at: [38.2, -11.0]
    facing: 90
  - id: elevator_sign
    label: Elevator floor sign (3) between the elevator doors
    at: [27.0, -1.6]
    facing: 90
  - id: floor_directory
    label: Floor directory on the elevator vestibule's west wall
    at: [25.5, -0.8]
    facing: 0
  - id: elevator_call_buttons
    label: Elevator call buttons on the vestibule's east wall
    at: [28.5, -0.8]
    facing: 180
  - id: office_door_frame
    label: Door frame of office 345, seen from inside
    at: [38.0, -6.2]
    facing: 270
  - id: exit_sign_west
    label: Exit sign over the west stair door
    at: [0, 1.2]
    facing: 0
  - id: restroom_sign
    label: Restroom sign
    at: [8.0, 2.4]
    facing: 270
  - id: bulletin_board
    label: Department bulletin board
    at: [15.0, 0]
    facing: 90
  - id: classroom_sign
    label: Room 321 door sign
    at: [21.5, 2.4]
    facing: 270
  - id: lab_door_sign
    label: Robotics lab door sign
    at: [37.6, 10.0]
    facing: 0
  - id: extinguisher_cabinet
    label: Fire extinguisher cabinet
    at: [40.0, 12.5]
    facing: 180
  - id: exit_sign_east
    label: Exit sign over the east stair door (office wing)
    at: [44.0, -5.0]
    facing: 180
starts:
  - id: elevators           # just outside the elevators, facing down the corridor
    at: [27.0, 0.9]
    heading: 0
  - id: west_stairs
    at: [1.2, 1.2]
    heading: 0
  - id: dana_door
    at: [38.8, 16.3]
    heading: 270
  - id: office_desk
    at: [39.5, -8.5]
    heading: 180
goals:
  # Paper Figure 8: three approaches from the elevators.
  - id: snell_dana_doorway
    at: [38.8, 16.5]
    radius: 1.0
  # Paper Figure 9: four approaches from the elevators, round two corners.
  - id: office
    at: [38.2, -9.8]
    radius: 1.0
  # Easy from the elevators: one approach.
  - id: vending_machine
    at: [38.2, 0.6]
    radius: 0.9
  - id: elevators
    at: [27.0, -0.6]
    radius: 0.9
  # Hard from the east: 30+ m of corridor, a chain of wall signs.
  - id: west_stairs
    at: [1.2, 1.2]
    radius: 1.0
