# Generated from crisman1993.yaml by hand: only name, description and sonar.model differ. Keep in step.
# The robot of Crisman (1993), "Deictic Primitives for General Purpose
# Navigation": an active stereo head (two pan cameras on a panning head) on a
# mobile base with a ring of 24 sonars. Values marked (paper) are the paper's;
# the others it does not give, and are our choices (docs/robot-model.md).
name: crisman1993_corners
description: The crisman1993 profile with the paper's corner sonar model (section 4.4.2)

control_period: 0.1      # s (paper: the slowest frame took 100 ms)
substeps: 10             # integration sub-steps per control period
max_speed: 3.0           # m/s (paper)
max_accel: 6.0           # m/s^2 (ours: the paper limits velocity and acceleration, value not given; 2.0 before
                         # the reproduction: it alone cost about 1 s on Figure 6, docs/paper-reproduction.md)
radius: 0.25             # m (ours: a small indoor base)
joint_model: first_order # the paper's exp(-rate t) response; or critically_damped

# The paper writes the response as exp(-t/tau) with tau = 50, 10, 5, but also
# requires cameras faster than head faster than base: read as rates (1/s).
joints:
  camera_left:  {rate: 50, max_velocity_deg: 90, min_deg: -90, max_deg: 90}   # (paper) relative to the head
  camera_right: {rate: 50, max_velocity_deg: 90, min_deg: -90, max_deg: 90}   # (paper)
  head_pan:     {rate: 10, max_velocity_deg: 60, min_deg: -150, max_deg: 150} # (paper) relative to the base; range ours
  base:         {rate: 5,  max_velocity_deg: 30}                              # (paper) the base heading

stereo_baseline: 0.30    # m (ours)
camera:
  fov_deg: 80            # (ours: the paper's first target, 35 deg off-axis, is "at the limit of the field of view")
  pixels: 512            # (ours)
  pixel_noise: 0.5       # px, std dev (ours)
tracking_range: 15.0     # m (ours)
lost_timeout: 1.0        # s out of sight before the primitive fails (ours)

sonar:
  count: 24              # (paper)
  cone_deg: 30           # (paper)
  max_range_m: 6.0       # (ours; a Polaroid sensor reaches about 10 m)
  min_range_m: 0.05
  noise_m: 0.02          # std dev (ours)
  model: corners          # the paper's cheap model: polygon corners, interpolated between sensors

mediator:
  safety_distance_m: 1.0 # a reading below this blocks its steering direction (ours)
  lookahead_s: 0.5       # ... plus the distance covered in this time at the current speed (ours; 1.0 before)
  side_distance_m: 0.3   # readings below this within 45 deg block a direction too (ours; 0.45 before)
  speed_gain: 1.0        # 1/s: speed <= gain * (free distance ahead - radius): slower when closer
  steering_step_deg: 30  # (paper: the sonar's resolution)
  min_speed: 0.05        # m/s
  target_gain: 6.0       # 1/s: slows into the stop distance (2.0 before; trails a 1 m/s target by 1/6 m)
  brake_fraction: 0.75   # of max_accel planned by the braking law v <= sqrt(2 f a s) (ours)
  turn_slowdown: 1.0     # speed x (1 - k + k cos(steering angle)) while the base turns (ours; 0 = none)
  turn_slowdown_goal: 1  # ... the angle: the larger of the steering angle and the goal's bearing (0: steering only, before)
  corridor: 1            # 1: only echoes that can lie in the robot's corridor block (0: any echo in the cone, before)
  corridor_margin_m: 0.1 # m: corridor half-width = radius + this
  vergence_fraction: 0.3 # close no faster than asks this fraction of the cameras' 90 deg/s of vergence (0 = off)

# How the head's servos are coupled and when a stereo range is trusted (ours, docs/robot-model.md).
tracker:
  servo_coupling: 1      # 1: servos read the joint below at the sub-step rate, cameras hold their world gaze (0: per period, before)
  range_frames: 3        # consecutive converged frames a stopping range must agree over (at most 32)
  range_tolerance: 0.05  # relative spread allowed among them
  converged_deg: 1.0     # both images within this of centre: converged
