# The overnight sweep (issue 15, item 5): 200 environments that no one drew and
# none of which is a committed file. Every one is generated from its family,
# seed and parameters (docs/generate.md) when the experiment is loaded; 40 of
# them go through the Moving AI or ROS map_server format first and are imported
# back (the grid's exact polygons, automatic landmarks), as a lab's own maps
# would be. The results record each environment's family, seed, parameters and
# generator version (config "generated"), and its full text (the store's
# environments table). Wall time on the 2-core machine and the cluster
# projection: docs/cluster.md, "The overnight sweep".
name: overnight
description: 200 generated environments (office, home, maze, warehouse, rock field; 40 through Moving AI and ROS maps) x every primitive set
environments:
  - {family: office, seeds: [0, 39]}
  - {family: home, seeds: [0, 39]}
  - {family: maze, seeds: [0, 29]}
  - {family: warehouse, seeds: [0, 19]}
  - {family: rocks, seeds: [0, 29]}
  - {family: maze, seeds: [100, 119], format: movingai, cell_size_m: 0.2}
  - {family: rocks, seeds: [100, 109], params: {width_m: 20, depth_m: 15, rocks: 12}, format: ros, cell_size_m: 0.1}
  - {family: home, seeds: [100, 109], format: ros, cell_size_m: 0.05}
primitive_sets: [approach_only, paper, full]
robot: crisman1993
repetitions: 10
seed: 1
traces: 1
planner:
  max_commands: auto
