# The paper's stability finding (Crisman 1993, section 4.6): with equal joint
# response rates the cameras, head and base oscillate; the motion is smooth only
# when cameras > head > base (the paper's 50, 50, 10, 5 per second). Each
# variant sets the four rates together; the paper's ordering is the last one.
# Measures and results: docs/stability.md (the moving target shows it best).
name: stability
description: Joint response rates - all equal vs the paper's ordering (cameras 50, head 10, base 5)
environments: [crisman1993_open_field, crisman1993_moving_target]
primitive_sets: [approach_only]
robot: crisman1993
repetitions: 5
seed: 1993
traces: 5            # keep every trace: the analysis looks at oscillation in them
variants:
  - {robot.joints.camera_left.rate: 5,  robot.joints.camera_right.rate: 5,  robot.joints.head_pan.rate: 5,  robot.joints.base.rate: 5}
  - {robot.joints.camera_left.rate: 10, robot.joints.camera_right.rate: 10, robot.joints.head_pan.rate: 10, robot.joints.base.rate: 10}
  - {robot.joints.camera_left.rate: 20, robot.joints.camera_right.rate: 20, robot.joints.head_pan.rate: 20, robot.joints.base.rate: 20}
  - {robot.joints.camera_left.rate: 50, robot.joints.camera_right.rate: 50, robot.joints.head_pan.rate: 50, robot.joints.base.rate: 50}
  - {robot.joints.camera_left.rate: 50, robot.joints.camera_right.rate: 50, robot.joints.head_pan.rate: 10, robot.joints.base.rate: 5}
