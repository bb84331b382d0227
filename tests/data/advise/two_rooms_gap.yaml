# Advisor test (tests/advise/advise_test.cpp, tests/app/advise_app_test.cpp):
# two 5 x 5 m rooms joined by a 1 m door in a 0.2 m wall. The west room keeps
# its poster; the east room's only landmark (a poster on its east wall at
# (10.2, 2.5), facing west) was removed, so its goal has no landmark near it.
# Origin at the west room's south-west corner, +x east, +y north.
name: two_rooms_gap
boundary:
  - [0, 0]
  - [5, 0]
  - [5, 2]
  - [5.2, 2]
  - [5.2, 0]
  - [10.2, 0]
  - [10.2, 5]
  - [5.2, 5]
  - [5.2, 3]
  - [5, 3]
  - [5, 5]
  - [0, 5]
landmarks:
  - id: west_poster
    label: Poster on the west room's west wall
    at: [0, 2.5]
    facing: 0
starts:
  - {id: west_start, at: [2.5, 1.0], heading: 180}
  - {id: east_start, at: [7.7, 1.0], heading: 0}
goals:
  - {id: west_goal, at: [1.0, 2.5], radius: 0.9}   # 1 m in front of the west poster
  - {id: east_goal, at: [9.2, 2.5], radius: 0.9}   # 1 m in front of where the east poster was
