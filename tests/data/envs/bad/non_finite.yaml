name: non_finite
boundary: [[0, 0], [.nan, 0], [10, 8], [0, 8]]
landmarks:
  - id: l1
    at: [.inf, 1]
starts:
  - id: s1
    at: [-.inf, 1]
goals:
  - id: g1
    at: [9, 7]
    radius: 1e999
