# The fixed sweep `deixis bench` runs at 1 and 2 threads for the runner's
# parallel efficiency T1 / (2 T2): 264 tasks, about 5 s on one core, the
# longest under a tenth of the total. Environments with the longest tasks come
# first, so the many short ones at the end even out the two threads' finish.
name: bench
description: Fixed sweep for deixis bench (parallel efficiency)
environments: [office_suite, living_room, plant_floor, snell_third_floor, u_trap, planetary_rock_field]
primitive_sets: [approach_only, paper]
robot: crisman1993
repetitions: 4
seed: 3
traces: 0
planner:
  max_commands: 3
  max_expansions: 40
