# The robot of Crisman (1993), "Deictic Primitives for General Purpose
# Navigation": an active stereo head (two pan cameras on a panning head) on a
# mobile base with a ring of 24 sonars. Values marked (paper) are the paper's;
# the others it does not give, and are our choices (docs/robot-model.md).
name: crisman1993
description: Active stereo head on a mobile base with a 24-sonar ring (Crisman 1993)

control_period: 0.1      # s (paper: the slowest frame took 100 ms)
substeps: 10             # integration sub-steps per control period
max_speed: 3.0           # m/s (paper)
max_accel: 2.0           # m/s^2 (ours: the paper limits velocity and acceleration, value not given)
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
  model: exact           # nearest point of every wall part in the cone; `corners` is the paper's cheap model

mediator:
  safety_distance_m: 1.0 # a reading below this blocks its steering direction (ours)
  lookahead_s: 1.0       # ... plus the distance covered in this time at the current speed (ours)
  side_distance_m: 0.45  # readings below this within 45 deg block a direction too (ours)
  speed_gain: 1.0        # 1/s: speed <= gain * (free distance ahead - radius): slower when closer
  steering_step_deg: 30  # (paper: the sonar's resolution)
  min_speed: 0.05        # m/s
  target_gain: 2.0       # 1/s: slows into the stop distance
