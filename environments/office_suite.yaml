# An office suite: a reception (8 x 12 m) opening onto a 1.8 m corridor with
# offices, a kitchen, a server closet and a meeting room (two doors) off it.
# Interior walls 0.2 m; doors 0.9-1.2 m; door signs hang over the doors (at the
# door's centre on the corridor wall line), so approaching one stops the robot
# in front of the door. Origin at the reception's south-west corner, +x east.
# Deliberately hard: office 303 (poster off the door's axis), the meeting room
# (whiteboard behind the table); deliberately unreachable: the server closet
# (boxes leave a 0.4 m gap, the robot is 0.5 m wide).
# Generated once by a throwaway helper; edit this file directly.
name: office_suite
description: >-
  Office suite, 30 x 12 m: reception, a 22 m corridor, five offices, a
  kitchen, a meeting room and a server closet behind a 0.4 m gap; door
  signs, posters and exit signs.
boundary:
  - [0, 0]    # reception, 8 x 12 m; main entrance in its west wall
  - [8, 0]
  - [8, 5]    # corridor south wall, x 8..30
  - [9, 5]    # kitchen door, 1.2 m
  - [9, 4.8]
  - [8.2, 4.8]
  - [8.2, 0]
  - [12.4, 0]
  - [12.4, 4.8]
  - [10.2, 4.8]
  - [10.2, 5]
  - [13.4, 5]    # server_closet door, 0.9 m
  - [13.4, 4.8]
  - [12.6, 4.8]
  - [12.6, 2.6]
  - [14.6, 2.6]
  - [14.6, 4.8]
  - [14.3, 4.8]
  - [14.3, 5]
  - [17.8, 5]    # office_304 door, 0.9 m
  - [17.8, 4.8]
  - [14.8, 4.8]
  - [14.8, 0]
  - [19.4, 0]
  - [19.4, 4.8]
  - [18.7, 4.8]
  - [18.7, 5]
  - [22.3, 5]    # office_305 door, 0.9 m
  - [22.3, 4.8]
  - [19.6, 4.8]
  - [19.6, 0]
  - [24.6, 0]
  - [24.6, 4.8]
  - [23.2, 4.8]
  - [23.2, 5]
  - [28.2, 5]    # office_306 door, 0.9 m
  - [28.2, 4.8]
  - [24.8, 4.8]
  - [24.8, 0]
  - [30, 0]
  - [30, 4.8]
  - [29.1, 4.8]
  - [29.1, 5]
  - [30, 5]    # east end: fire exit
  - [30, 6.8]    # corridor north wall, x 30..8
  - [29.1, 6.8]    # meeting_room doors, x 22.2..29.1
  - [29.1, 7]
  - [30, 7]
  - [30, 12]
  - [21.4, 12]
  - [21.4, 7]
  - [22.2, 7]
  - [22.2, 6.8]
  - [18.7, 6.8]    # office_303 door, x 17.8..18.7
  - [18.7, 7]
  - [21.2, 7]
  - [21.2, 12]
  - [17, 12]
  - [17, 7]
  - [17.8, 7]
  - [17.8, 6.8]
  - [14.3, 6.8]    # office_302 door, x 13.4..14.3
  - [14.3, 7]
  - [16.8, 7]
  - [16.8, 12]
  - [12.6, 12]
  - [12.6, 7]
  - [13.4, 7]
  - [13.4, 6.8]
  - [9.9, 6.8]    # office_301 door, x 9.0..9.9
  - [9.9, 7]
  - [12.4, 7]
  - [12.4, 12]
  - [8.2, 12]
  - [8.2, 7]
  - [9, 7]
  - [9, 6.8]
  - [8, 6.8]
  - [8, 12]
  - [0, 12]
obstacles:
  - id: meeting_room_wall
    polygon: [[23.4, 6.8], [28.2, 6.8], [28.2, 7], [23.4, 7]]
  - id: reception_desk
    polygon: [[3, 7.6], [5, 7.6], [5, 6.2], [5.6, 6.2], [5.6, 8.3], [3, 8.3]]
  - id: waiting_sofa
    polygon: [[0, 1], [0.8, 1], [0.8, 3.4], [0, 3.4]]
  - id: lobby_planter
    polygon: [[7, 0], [8, 0], [8, 1], [7, 1]]
  - id: office_301_desk
    polygon: [[11.4, 9], [12.4, 9], [12.4, 11], [11.4, 11]]
  - id: office_302_desk
    polygon: [[15.8, 9], [16.8, 9], [16.8, 11], [15.8, 11]]
  - id: office_303_desk
    polygon: [[17, 10.4], [19, 10.4], [19, 12], [17, 12]]
  - id: meeting_table
    polygon: [[23.5, 8.6], [28, 8.6], [28, 10.4], [23.5, 10.4]]
  - id: kitchen_counter
    polygon: [[8.2, 0], [10, 0], [10, 0.6], [8.2, 0.6]]
  - id: kitchen_table
    polygon: [[10.2, 2], [11.4, 2], [11.4, 3], [10.2, 3]]
  - id: closet_boxes
    polygon: [[12.6, 4], [13.9, 4], [13.9, 4.8], [12.6, 4.8]]
  - id: office_304_desk
    polygon: [[14.8, 0], [17, 0], [17, 0.8], [14.8, 0.8]]
  - id: office_305_desk
    polygon: [[19.6, 1], [20.6, 1], [20.6, 3.4], [19.6, 3.4]]
  - id: office_306_desk
    polygon: [[24.8, 0], [26.8, 0], [26.8, 0.8], [24.8, 0.8]]
landmarks:
  - id: entrance_exit_sign
    label: Exit sign over the main entrance
    at: [0, 6]
    facing: 0
  - id: company_logo
    label: Company logo on the reception wall
    at: [4.3, 12]
    facing: 270
  - id: reception_sign
    label: Reception sign on the desk front
    at: [4, 7.6]
    facing: 270
  - id: directory_board
    label: Office directory board
    at: [8, 9.5]
    facing: 180
  - id: lobby_plant
    label: Potted palm by the corridor
    at: [7.5, 1]
    facing: 90
  - id: corridor_sign
    label: Corridor sign 'Offices 301-306' at the corridor mouth
    at: [8, 5.9]
    facing: 180
  - id: sign_301
    label: Room 301 door sign
    at: [9.45, 6.8]
    facing: 270
  - id: frame_301
    label: Door frame seen from inside office 301
    at: [9.45, 7]
    facing: 90
  - id: sign_302
    label: Room 302 door sign
    at: [13.85, 6.8]
    facing: 270
  - id: frame_302
    label: Door frame seen from inside office 302
    at: [13.85, 7]
    facing: 90
  - id: sign_303
    label: Room 303 door sign
    at: [18.25, 6.8]
    facing: 270
  - id: frame_303
    label: Door frame seen from inside office 303
    at: [18.25, 7]
    facing: 90
  - id: sign_meeting_west
    label: Meeting room sign (west door)
    at: [22.8, 6.8]
    facing: 270
  - id: frame_meeting_west
    label: Door frame seen from inside the meeting room (west door)
    at: [22.8, 7]
    facing: 90
  - id: sign_meeting_east
    label: Meeting room sign (east door)
    at: [28.65, 6.8]
    facing: 270
  - id: frame_meeting_east
    label: Door frame seen from inside the meeting room (east door)
    at: [28.65, 7]
    facing: 90
  - id: sign_kitchen
    label: Kitchen sign
    at: [9.6, 5]
    facing: 90
  - id: frame_kitchen
    label: Door frame seen from inside the kitchen
    at: [9.6, 4.8]
    facing: 270
  - id: sign_server
    label: Server room sign
    at: [13.85, 5]
    facing: 90
  - id: sign_304
    label: Room 304 door sign
    at: [18.25, 5]
    facing: 90
  - id: frame_304
    label: Door frame seen from inside office 304
    at: [18.25, 4.8]
    facing: 270
  - id: sign_305
    label: Room 305 door sign
    at: [22.75, 5]
    facing: 90
  - id: frame_305
    label: Door frame seen from inside office 305
    at: [22.75, 4.8]
    facing: 270
  - id: sign_306
    label: Room 306 door sign
    at: [28.65, 5]
    facing: 90
  - id: frame_306
    label: Door frame seen from inside office 306
    at: [28.65, 4.8]
    facing: 270
  - id: exit_sign_east
    label: Exit sign over the fire exit
    at: [30, 5.9]
    facing: 180
  - id: jamb_303_west
    label: Door jamb of office 303, west side
    at: [17.8, 6.8]
    facing: 270
  - id: jamb_303_east
    label: Door jamb of office 303, east side
    at: [18.7, 6.8]
    facing: 270
  - id: poster_301
    label: Poster in office 301
    at: [9.45, 12]
    facing: 270
  - id: poster_302
    label: Poster in office 302
    at: [13.85, 12]
    facing: 270
  - id: poster_303
    label: Poster in office 303 (east wall, off the door's axis)
    at: [21.2, 9]
    facing: 180
  - id: poster_304
    label: Poster in office 304
    at: [18.25, 0]
    facing: 90
  - id: poster_305
    label: Poster in office 305
    at: [22.75, 0]
    facing: 90
  - id: poster_306
    label: Poster in office 306
    at: [28.65, 0]
    facing: 90
  - id: whiteboard
    label: Whiteboard behind the meeting table
    at: [25.75, 12]
    facing: 270
  - id: projector_screen
    label: Projector screen, meeting room east wall
    at: [30, 9.5]
    facing: 180
  - id: conference_phone
    label: Conference phone at the table's west end
    at: [23.5, 9.5]
    facing: 180
  - id: coffee_machine
    label: Coffee machine on the kitchen counter
    at: [9.1, 0.6]
    facing: 90
  - id: server_rack_leds
    label: Server rack status LEDs (seen through the gap)
    at: [13.85, 2.6]
    facing: 90
starts:
  - id: entrance    # just inside the main entrance
    at: [0.8, 6]
    heading: 0
  - id: reception_desk    # behind the reception desk
    at: [4.3, 9.1]
    heading: 270
  - id: office_305
    at: [21.8, 2.4]
    heading: 90
  - id: meeting_room    # north-west corner, beside the table
    at: [22.4, 11.2]
    heading: 0
goals:
  # easy: approach the reception sign
  - id: reception
    at: [4, 6.6]
    radius: 0.75
  # approach the door sign, then the poster seen through the door
  - id: office_301
    at: [9.45, 11]
    radius: 0.9
  # hard: its poster is off the door's axis; go_between the jambs first
  - id: office_303
    at: [20.2, 9]
    radius: 0.9
  # hard: in front of the whiteboard's west half, which the table hides from both doors; pass the table first
  - id: meeting_room
    at: [25.2, 11.1]
    radius: 1.0
  # approach the coffee machine
  - id: kitchen
    at: [9.1, 1.6]
    radius: 0.9
  # easy along the corridor: approach the exit sign
  - id: fire_exit
    at: [29, 5.9]
    radius: 0.75
  # unreachable: the only way in is a 0.4 m gap
  - id: server_closet
    at: [13.85, 3.3]
    radius: 0.6
