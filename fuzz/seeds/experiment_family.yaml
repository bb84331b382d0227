# A seed with generated environments (experiments/overnight.yaml, 200 of
# them, takes about 30 s per input under the sanitizers: not a seed).
name: family_seed
environments:
  - {family: office, seeds: [0, 1], params: {rooms_per_side: 2, sides: 1}}
  - {family: maze, seeds: 3, format: movingai, cell_size_m: 0.2}
  - {family: rocks, seed_list: [5], params: {width_m: 12, depth_m: 10, rocks: 4}, format: ros, cell_size_m: 0.1}
primitive_sets: [approach_only, paper]
repetitions: 2
seed: 3
planner:
  max_commands: auto
