# Seed: a robot file that overrides a few nested parameters.
name: seed_robot
radius: 0.3
joint_model: critically_damped
joints:
  head_pan: {rate: 8}
sonar: {count: 12, model: corners}
mediator:
  steering_step_deg: 15
