# An industrial plant floor for a remote maintenance robot (the paper's "expert
# at plant maintenance could obtain diagnostic information remotely"): a 40 x
# 25 m hall with a row of CNC machines, a press line, a pipe rack on columns,
# two storage tanks with gauges, pallet storage, a fenced transformer cage and a
# control room off the east wall. Landmarks are what a maintenance operator
# points at: control panels, gauges, valves, warning signs. Origin at the
# hall's south-west corner, +x east, +y north.
# Deliberately hard: the gauge on tank B's far (east) side. Deliberately
# unreachable: the transformer's gauge, seen through the cage's chained gate
# (a 0.4 m gap; the robot is 0.5 m wide).
name: plant_floor
description: >-
  Plant floor, 40 x 25 m, plus a 5.8 x 7 m control room: CNC machines, presses,
  a pipe rack, two tanks, pallets, a transformer cage behind a 0.4 m gate;
  control panels, gauges, valves and warning signs as landmarks.
boundary:
  - [0, 0]
  - [40, 0]
  - [40, 17.5]      # control room door, 1.0 m, through a 0.2 m wall
  - [40.2, 17.5]
  - [40.2, 15]      # control room, x 40.2..46, y 15..22
  - [46, 15]
  - [46, 22]
  - [40.2, 22]
  - [40.2, 18.5]
  - [40, 18.5]
  - [40, 25]
  - [0, 25]
obstacles:
  # South row: four CNC machines, 2 m apart, 2 m from the south wall.
  - id: cnc_1
    polygon: [[4.0, 2.0], [7.5, 2.0], [7.5, 4.5], [4.0, 4.5]]
  - id: cnc_2
    polygon: [[9.5, 2.0], [13.0, 2.0], [13.0, 4.5], [9.5, 4.5]]
  - id: cnc_3
    polygon: [[15.0, 2.0], [18.5, 2.0], [18.5, 4.5], [15.0, 4.5]]
  - id: cnc_4
    polygon: [[20.5, 2.0], [24.0, 2.0], [24.0, 4.5], [20.5, 4.5]]
  # Press line, 3.5 m north of the CNC row.
  - id: press_1
    polygon: [[4.0, 8.0], [8.0, 8.0], [8.0, 10.5], [4.0, 10.5]]
  - id: press_2
    polygon: [[10.0, 8.0], [14.0, 8.0], [14.0, 10.5], [10.0, 10.5]]
  - id: press_3
    polygon: [[16.0, 8.0], [20.0, 8.0], [20.0, 10.5], [16.0, 10.5]]
  # Pipe rack: the pipes run overhead; its columns (0.4 m, 4 m apart) are on the floor.
  - id: rack_column_1
    polygon: [[3.8, 13.0], [4.2, 13.0], [4.2, 13.4], [3.8, 13.4]]
  - id: rack_column_2
    polygon: [[7.8, 13.0], [8.2, 13.0], [8.2, 13.4], [7.8, 13.4]]
  - id: rack_column_3
    polygon: [[11.8, 13.0], [12.2, 13.0], [12.2, 13.4], [11.8, 13.4]]
  - id: rack_column_4
    polygon: [[15.8, 13.0], [16.2, 13.0], [16.2, 13.4], [15.8, 13.4]]
  - id: rack_column_5
    polygon: [[19.8, 13.0], [20.2, 13.0], [20.2, 13.4], [19.8, 13.4]]
  - id: rack_column_6
    polygon: [[23.8, 13.0], [24.2, 13.0], [24.2, 13.4], [23.8, 13.4]]
  - id: rack_column_7
    polygon: [[27.8, 13.0], [28.2, 13.0], [28.2, 13.4], [27.8, 13.4]]
  - id: pump_skid         # under the pipe rack, 1 m north of the columns
    polygon: [[13.0, 14.4], [15.0, 14.4], [15.0, 16.0], [13.0, 16.0]]
  # Storage tanks, 4.4 m across, 1.4 m apart; tank B is 2.5 m from the east wall.
  - id: tank_a
    polygon: [[32.033, 7.842], [30.842, 9.033], [29.158, 9.033], [27.967, 7.842], [27.967, 6.158], [29.158, 4.967], [30.842, 4.967], [32.033, 6.158]]
  - id: tank_b
    polygon: [[37.533, 7.842], [36.342, 9.033], [34.658, 9.033], [33.467, 7.842], [33.467, 6.158], [34.658, 4.967], [36.342, 4.967], [37.533, 6.158]]
  # Pallet storage along the north wall.
  - id: pallets_1
    polygon: [[10.0, 20.0], [14.0, 20.0], [14.0, 23.5], [10.0, 23.5]]
  - id: pallets_2
    polygon: [[16.0, 20.0], [20.0, 20.0], [20.0, 23.5], [16.0, 23.5]]
  - id: pallets_3
    polygon: [[22.0, 20.0], [26.0, 20.0], [26.0, 23.5], [22.0, 23.5]]
  # Transformer cage in the north-west corner: fence 0.1 m, gate chained
  # leaving 0.4 m (x 3.0..3.4).
  - id: cage_fence_west
    polygon: [[0.0, 18.0], [3.0, 18.0], [3.0, 18.1], [0.0, 18.1]]
  - id: cage_fence_east
    polygon: [[3.4, 18.0], [7.1, 18.0], [7.1, 25.0], [7.0, 25.0], [7.0, 18.1], [3.4, 18.1]]
  - id: transformer
    polygon: [[1.5, 20.5], [5.0, 20.5], [5.0, 23.5], [1.5, 23.5]]
  - id: electrical_cabinet
    polygon: [[30.0, 17.0], [31.0, 17.0], [31.0, 19.0], [30.0, 19.0]]
  - id: control_desk
    polygon: [[43.0, 15.0], [45.5, 15.0], [45.5, 16.2], [43.0, 16.2]]
landmarks:
  - id: cnc_1_panel
    label: CNC 1 control panel
    at: [5.75, 4.5]
    facing: 90
  - id: cnc_2_panel
    label: CNC 2 control panel
    at: [11.25, 4.5]
    facing: 90
  - id: cnc_3_panel
    label: CNC 3 control panel
    at: [16.75, 4.5]
    facing: 90
  - id: cnc_4_panel
    label: CNC 4 control panel
    at: [22.25, 4.5]
    facing: 90
  - id: cnc_3_coolant_gauge
    label: CNC 3 coolant gauge (rear)
    at: [16.75, 2.0]
    facing: 270
  - id: press_1_light
    label: Press 1 stack light
    at: [6.0, 8.0]
    facing: 270
  - id: press_2_panel
    label: Press 2 control panel
    at: [12.0, 10.5]
    facing: 90
  - id: press_3_hydraulic_gauge
    label: Press 3 hydraulic pressure gauge
    at: [18.0, 8.0]
    facing: 270
  - id: press_3_guard_sign
    label: Press 3 light-curtain warning sign
    at: [18.0, 10.5]
    facing: 90
  - id: valve_handwheel
    label: Red valve handwheel on pipe rack column 4
    at: [16.0, 13.0]
    facing: 270
  - id: pump_gauge
    label: Pump discharge pressure gauge (north-east corner of the skid)
    at: [15.0, 16.0]
    facing: 45
  - id: tank_a_gauge
    label: Tank A level gauge (west side)
    at: [27.967, 7.0]
    facing: 180
  - id: tank_a_nameplate
    label: Tank A nameplate (north side)
    at: [30.0, 9.033]
    facing: 90
  - id: column_7_plate
    label: ID plate on pipe rack column 7
    at: [28.0, 13.4]
    facing: 90
  - id: tank_b_gauge
    label: Tank B pressure gauge (east side, facing the wall)
    at: [37.533, 7.0]
    facing: 0
  - id: hv_sign
    label: High-voltage warning sign on the cage fence
    at: [5.0, 18.0]
    facing: 270
  - id: transformer_gauge
    label: Transformer temperature gauge (through the gate)
    at: [3.2, 20.5]
    facing: 270
  - id: dock_door_sign
    label: Loading dock door sign
    at: [19.5, 0]
    facing: 90
  - id: forklift_sign
    label: Forklift crossing sign
    at: [0, 11.5]
    facing: 0
  - id: hearing_sign
    label: Hearing protection required sign
    at: [21.0, 25.0]
    facing: 270
  - id: eyewash_sign
    label: Eye-wash station sign
    at: [32.0, 25.0]
    facing: 270
  - id: extinguisher_sign
    label: Fire extinguisher sign
    at: [40.0, 11.0]
    facing: 180
  - id: control_room_sign
    label: Control room sign over the door
    at: [40.0, 18.0]
    facing: 180
  - id: muster_point
    label: Assembly point sign on a post (two-sided)
    at: [26.0, 17.5]
  - id: cabinet_label
    label: Electrical cabinet door label (MCC-2)
    at: [31.0, 18.0]
    facing: 0
  - id: control_room_exit_sign
    label: Exit sign over the control room door (inside)
    at: [40.2, 18.0]
    facing: 0
  - id: scada_display
    label: SCADA wall display in the control room
    at: [46.0, 18.0]
    facing: 180
  - id: hmi_screen
    label: Control desk HMI screen
    at: [44.25, 16.2]
    facing: 90
starts:
  - id: charging_dock       # the maintenance robot's charger
    at: [1.5, 1.5]
    heading: 45
  - id: loading_dock
    at: [19.5, 1.0]
    heading: 90
  - id: north_aisle
    at: [30.0, 21.0]
    heading: 180
  - id: control_room
    at: [42.0, 20.5]
    heading: 270
goals:
  # Medium: on the main floor; 2 commands from the charger or the dock for
  # cnc_2, more for the valve (approaches from the side stop off its front).
  - id: cnc_2
    at: [11.25, 5.5]
    radius: 1.0
  - id: valve
    at: [16.0, 12.0]
    radius: 1.0
  # Through the door: control-room sign, then the SCADA display.
  - id: control_room
    at: [45.0, 18.0]
    radius: 1.0
  - id: pump
    at: [15.7, 16.7]
    radius: 1.0
  # Hard: tank B's gauge faces the east wall, 2.5 m away: only the strip
  # between tank and wall sees it (come in from the north, by the extinguisher sign).
  - id: tank_b_gauge
    at: [38.45, 7.3]
    radius: 1.0
  # Unreachable: inside the cage, behind the 0.4 m gate.
  - id: transformer
    at: [3.2, 19.5]
    radius: 0.75
