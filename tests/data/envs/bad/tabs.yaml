name: tabs
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
starts:
	- id: s1
	  at: [1, 1]
goals:
  - id: g1
    at: [9, 7]
