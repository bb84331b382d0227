# The paper's two fields (Crisman 1993, section 4.5, Figures 6 and 7) with the
# bundled profile, over every start-goal pair. The claims themselves (the
# origin start, `approach target`) are run by `deixis reproduce`
# (docs/paper-reproduction.md); this experiment puts the same fields and
# profile through the planner and executor.
name: paper_fields
description: The Figure 6 and Figure 7 fields with the crisman1993 profile
environments: [crisman1993_open_field, crisman1993_moving_target]
primitive_sets: [approach_only, paper]
robot: crisman1993
repetitions: 5
seed: 1993
