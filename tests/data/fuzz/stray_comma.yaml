# Fuzz finding: a ',' where a YAML document starts made yaml-cpp 0.7's LoadAll
# loop forever, allocating (yaml-cpp issue #1040): every loader hung.
,# a comment with a stray comma in front
name: stray
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
