# The primitive catalog: parameters of each deictic primitive and the named
# primitive sets an experiment chooses from. Format: docs/primitives.md.
primitives:
  approach:            # the paper's primitive: "approach that"
    stop_distance_m: 1.0   # ends this close to the landmark
    timeout_s: 90
  pass_left:           # "pass to the left of that": keep it on the robot's left
    clearance_m: 1.0       # lateral distance kept from the landmark
    timeout_s: 90
  pass_right:
    clearance_m: 1.0
    timeout_s: 90
  go_between:          # through the midpoint of two landmarks (a doorway's jambs)
    overshoot_m: 1.0       # stops this far past the midpoint
    timeout_s: 90
  face:                # turn in place toward the landmark (an orientation constraint)
    tolerance_deg: 5
    timeout_s: 20

sets:
  approach_only: [approach]
  paper: [approach, pass_left, pass_right]
  full: [approach, pass_left, pass_right, go_between, face]
