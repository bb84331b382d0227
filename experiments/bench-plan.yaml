# The fixed sweep `deixis bench` plans and executes on one thread for the
# planning figures (plan_steps_per_task_catalog against
# exec_steps_per_task_catalog): the rock field and the office suite with the
# paper set and the catalog's planner bounds, 52 tasks.
name: bench_plan
description: Fixed sweep for deixis bench (planning against execution)
environments: [planetary_rock_field, office_suite]
primitive_sets: [paper]
robot: crisman1993
repetitions: 10
seed: 1
traces: 0
planner:
  max_commands: auto
