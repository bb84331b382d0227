# The paper's corner sonar model (section 4.4.2) against the exact one, on
# the paper's fields. `sonar.model` is a string, so it is set by a profile
# file rather than a sweep: catalog/robots/crisman1993_corners.yaml.
name: paper_corner_sonar
description: The Figure 6 and Figure 7 fields with the paper's corner sonar model
environments: [crisman1993_open_field, crisman1993_moving_target]
primitive_sets: [approach_only]
robot: crisman1993_corners
repetitions: 5
seed: 1993
