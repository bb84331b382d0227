# Seed: a primitive catalog with two primitives and two sets.
description: small
primitives:
  approach: {stop_distance_m: 0.5, timeout_s: 30}
  face:
sets:
  one: [approach]
  two: [approach, face]
