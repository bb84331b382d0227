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
traces: 1            # repetitions per task that keep a trace for the report
planner:
  max_commands: 6
  max_expansions: 400
