# The default sweep (the README's first command): every bundled environment,
# every start-goal pair, the three primitive sets of the catalog, 10 noisy
# executions of each plan. Format: docs/experiments.md.
name: catalog
description: Every bundled environment x every start-goal pair x {approach_only, paper, full}
environments: [environments/*.yaml]
primitive_sets: [approach_only, paper, full]
robot: crisman1993
repetitions: 10
seed: 1
traces: failures     # per task: the first failed run of each outcome and one success keep a trace
planner:
  max_commands: auto     # per pair, from its reference length and the tracking range (at least 6)
  # budgets per pair and set (defaults): max_expansions 6000, max_plan_steps 3000000;
  # candidates validated with 20 noisy rollouts, accepted at a 95% lower bound >= 0.8
