# The sweep of the advisor tests: the gap environment, two sets, few repetitions.
name: advise_gap
environments: [tests/data/advise/two_rooms_gap.yaml]
primitive_sets: [approach_only, paper]
repetitions: 3
seed: 1
