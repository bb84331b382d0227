# The stability grid of docs/paper-reproduction.md (Crisman 1993, section 4.6)
# as an experiment the runner can sweep: every rate triple (cameras, head,
# base, 1/s) on the Figure 6 and Figure 7 fields. `deixis reproduce` measures
# the same triples on the Figure 6 run directly (src/paper/reproduce.cpp);
# this file is for the catalog question: how the triples fare over all
# start-goal pairs.
name: paper_stability_grid
description: Joint response rates - ordered, equal and order-breaking triples (cameras, head, base)
environments: [crisman1993_open_field, crisman1993_moving_target]
primitive_sets: [approach_only]
robot: crisman1993
repetitions: 3
seed: 1993
traces: 3
variants:
  - {robot.joints.camera_left.rate: 50, robot.joints.camera_right.rate: 50, robot.joints.head_pan.rate: 10, robot.joints.base.rate: 5}
  - {robot.joints.camera_left.rate: 50, robot.joints.camera_right.rate: 50, robot.joints.head_pan.rate: 20, robot.joints.base.rate: 10}
  - {robot.joints.camera_left.rate: 40, robot.joints.camera_right.rate: 40, robot.joints.head_pan.rate: 20, robot.joints.base.rate: 5}
  - {robot.joints.camera_left.rate: 50, robot.joints.camera_right.rate: 50, robot.joints.head_pan.rate: 40, robot.joints.base.rate: 20}
  - {robot.joints.camera_left.rate: 30, robot.joints.camera_right.rate: 30, robot.joints.head_pan.rate: 20, robot.joints.base.rate: 10}
  - {robot.joints.camera_left.rate: 20, robot.joints.camera_right.rate: 20, robot.joints.head_pan.rate: 10, robot.joints.base.rate: 5}
  - {robot.joints.camera_left.rate: 50, robot.joints.camera_right.rate: 50, robot.joints.head_pan.rate: 20, robot.joints.base.rate: 5}
  - {robot.joints.camera_left.rate: 40, robot.joints.camera_right.rate: 40, robot.joints.head_pan.rate: 10, robot.joints.base.rate: 5}
  - {robot.joints.camera_left.rate: 10, robot.joints.camera_right.rate: 10, robot.joints.head_pan.rate: 10, robot.joints.base.rate: 10}
  - {robot.joints.camera_left.rate: 20, robot.joints.camera_right.rate: 20, robot.joints.head_pan.rate: 20, robot.joints.base.rate: 20}
  - {robot.joints.camera_left.rate: 50, robot.joints.camera_right.rate: 50, robot.joints.head_pan.rate: 50, robot.joints.base.rate: 50}
  - {robot.joints.camera_left.rate: 5, robot.joints.camera_right.rate: 5, robot.joints.head_pan.rate: 5, robot.joints.base.rate: 5}
  - {robot.joints.camera_left.rate: 10, robot.joints.camera_right.rate: 10, robot.joints.head_pan.rate: 50, robot.joints.base.rate: 5}
  - {robot.joints.camera_left.rate: 5, robot.joints.camera_right.rate: 5, robot.joints.head_pan.rate: 10, robot.joints.base.rate: 50}
  - {robot.joints.camera_left.rate: 10, robot.joints.camera_right.rate: 10, robot.joints.head_pan.rate: 5, robot.joints.base.rate: 50}
  - {robot.joints.camera_left.rate: 5, robot.joints.camera_right.rate: 5, robot.joints.head_pan.rate: 50, robot.joints.base.rate: 10}
  - {robot.joints.camera_left.rate: 20, robot.joints.camera_right.rate: 20, robot.joints.head_pan.rate: 50, robot.joints.base.rate: 10}
  - {robot.joints.camera_left.rate: 50, robot.joints.camera_right.rate: 50, robot.joints.head_pan.rate: 5, robot.joints.base.rate: 10}
