# The fixed sweep `deixis bench` runs at 1 and 2 threads for the runner's
# parallel efficiency T1 / (2 T2): enough tasks of similar size that load
# balance does not dominate.
name: bench
description: Fixed sweep for deixis bench (parallel efficiency)
environments: [living_room, snell_third_floor, office_suite]
primitive_sets: [approach_only]
robot: crisman1993
repetitions: 3
seed: 3
traces: 0
planner:
  max_commands: 3
  max_expansions: 40
