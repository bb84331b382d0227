name: script_label
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
obstacles:
  - id: crate
    polygon: [[4, 3], [6, 3], [6, 5], [4, 5]]
landmarks:
  - id: poster
    label: <script>alert(1)</script>
    at: [5, 8]
  - id: tv
    label: Television & "remote"
    at: [10, 4]
starts:
  - id: s1
    at: [1, 1]
goals:
  - id: g1
    at: [9, 7]
    radius: 0.5
