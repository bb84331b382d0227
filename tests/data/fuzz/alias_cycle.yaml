# Fuzz finding: an alias inside the node it names. The robot loader walked
# nested maps by recursion and overflowed the stack (docs/fuzzing.md).
a: &a {b: *a}
joints: *a
