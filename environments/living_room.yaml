# The paper's "standard living room" (Crisman 1993, section 5): a 6 x 5 m room
# with a sofa facing a TV, a coffee table, an armchair by the window, a
# bookshelf, a floor lamp and a plant; the door (open, its leaf standing into the
# room) leads to a 1.5 m hallway. Walls 0.1 m. Origin at the room's south-west
# corner, +x east, +y north. Free-space gaps are either >= 0.9 m (passable) or
# <= 0.3 m (pockets behind furniture), never in between.
name: living_room
description: >-
  Standard living room, 6 x 5 m, with a door to a hallway: sofa, armchair,
  coffee table, TV, bookshelf, lamp, plant, window; TV screen, picture frame,
  clock, doorknob, window latch and door frame as landmarks.
boundary:
  - [0, 0]
  - [6, 0]
  - [6, 5]
  - [0, 5]
  - [0, 4.3]       # door opening in the west wall, y 3.3 to 4.3 (1.0 m)
  - [-0.1, 4.3]
  - [-0.1, 6.0]    # hallway, x -1.6 to -0.1, y 1.5 to 6.0
  - [-1.6, 6.0]
  - [-1.6, 1.5]
  - [-0.1, 1.5]
  - [-0.1, 3.3]
  - [0, 3.3]
obstacles:
  # Door leaf, opened 90 degrees into the room from its hinge at (0, 4.3).
  - id: door_leaf
    polygon: [[0.0, 4.32], [0.9, 4.32], [0.9, 4.36], [0.0, 4.36]]
  - id: sofa               # faces east, towards the TV
    polygon: [[1.6, 1.4], [2.5, 1.4], [2.5, 3.6], [1.6, 3.6]]
  - id: coffee_table
    polygon: [[3.4, 1.6], [4.1, 1.6], [4.1, 2.5], [3.4, 2.5]]
  - id: tv_stand
    polygon: [[5.55, 2.2], [6.0, 2.2], [6.0, 3.4], [5.55, 3.4]]
  - id: armchair           # in the south-east corner, by the window
    polygon: [[4.9, 0.3], [5.7, 0.3], [5.7, 1.1], [4.9, 1.1]]
  - id: floor_lamp         # round base, 0.36 m
    polygon: [[4.666, 0.469], [4.569, 0.566], [4.431, 0.566], [4.334, 0.469], [4.334, 0.331], [4.431, 0.234], [4.569, 0.234], [4.666, 0.331]]
  - id: bookshelf
    polygon: [[2.4, 4.6], [4.2, 4.6], [4.2, 5.0], [2.4, 5.0]]
  - id: plant_pot          # in the north-east corner
    polygon: [[5.831, 4.696], [5.696, 4.831], [5.504, 4.831], [5.369, 4.696], [5.369, 4.504], [5.504, 4.369], [5.696, 4.369], [5.831, 4.504]]
landmarks:
  - id: tv_screen
    label: TV screen
    at: [5.55, 2.8]
    facing: 180
  - id: picture_frame
    label: Picture frame on the north wall
    at: [4.9, 5.0]
    facing: 270
  - id: clock
    label: Wall clock (behind the sofa)
    at: [0, 2.0]
    facing: 0
  - id: window_latch
    label: Window latch
    at: [3.2, 0]
    facing: 90
  - id: doorknob
    label: Doorknob on the open door
    at: [0.82, 4.32]
    facing: 270
  - id: door_frame_south
    label: Door frame, latch side
    at: [0, 3.3]
    facing: 0
  - id: door_frame_north
    label: Door frame, hinge side
    at: [0, 4.3]
    facing: 0
  - id: lamp
    label: Floor lamp
    at: [4.5, 0.566]
  - id: book_spines
    label: Row of red book spines
    at: [3.3, 4.6]
    facing: 270
  - id: fern
    label: Potted fern
    at: [5.4365, 4.4365]
  - id: hall_light_switch
    label: Hallway light switch beside the door
    at: [-0.1, 3.0]
    facing: 180
  - id: hall_mirror
    label: Hallway mirror, seen through the door
    at: [-1.6, 3.8]
    facing: 0
starts:
  - id: hallway
    at: [-0.85, 5.2]
    heading: 270
  - id: door
    at: [0.7, 3.8]
    heading: 0
  - id: sofa_seat           # between the sofa and the coffee table
    at: [2.95, 3.0]
    heading: 0
  - id: armchair           # just in front of the armchair
    at: [5.3, 1.65]
    heading: 135
goals:
  # Easy: approach the TV screen.
  - id: tv_viewing
    at: [4.55, 2.8]
    radius: 0.75
  # Easy: approach the window latch.
  - id: window
    at: [3.2, 1.0]
    radius: 0.75
  # Through the door: go_between the door frame, or approach the hall mirror.
  - id: hallway
    at: [-0.85, 3.8]
    radius: 0.75
  # Hard from the TV side: the clock behind the sofa is hidden by the sofa.
  - id: behind_sofa
    at: [0.8, 2.2]
    radius: 0.75
  - id: bookshelf
    at: [3.3, 3.6]
    radius: 0.75
