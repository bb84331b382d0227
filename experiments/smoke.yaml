# A small, quick experiment for tests and a first look: two environments, a
# few pairs, two primitive sets, 2 noisy executions per plan.
name: smoke
description: Smoke test - a few pairs of the open field and the U trap
environments: [crisman1993_open_field, u_trap]
primitive_sets: [approach_only, paper]
starts: [origin, west]          # the open field's origin, the U trap's west gate
goals: [at_target, red_flag, behind_u, shed_door]
robot: crisman1993
repetitions: 2
seed: 7
traces: 1
planner:
  max_commands: 3
  max_expansions: 60
