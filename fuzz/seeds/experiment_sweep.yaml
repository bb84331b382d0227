# Seed: an experiment with every section: params, sweep, variants, pairs.
name: seed_sweep
environments: [crisman1993_open_field, environments/u_trap.yaml]
primitive_sets: [approach_only, paper]
robot: crisman1993
repetitions: 2
seed: 5
traces: 1
planner: {max_commands: 2, max_expansions: 20, max_candidates: 10, quantum_xy_m: 0.2, quantum_heading_deg: 10}
episode: {max_time_s: 60, max_steps: 1000}
params: {robot.max_speed: 2.0}
sweep:
  robot.radius: [0.2, 0.25]
variants:
  - {primitives.approach.stop_distance_m: 1.0}
  - {primitives.approach.stop_distance_m: 0.5}
starts: [origin, west]
goals: [at_target, behind_u]
