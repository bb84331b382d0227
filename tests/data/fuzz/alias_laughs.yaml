# Fuzz finding: nested aliases double the tree per level (a "billion laughs"):
# 2^24 leaves from 26 lines; the robot loader walked them all and hung (docs/fuzzing.md).
m0: &m0 {x: 1}
m1: &m1 {a: *m0, b: *m0}
m2: &m2 {a: *m1, b: *m1}
m3: &m3 {a: *m2, b: *m2}
m4: &m4 {a: *m3, b: *m3}
m5: &m5 {a: *m4, b: *m4}
m6: &m6 {a: *m5, b: *m5}
m7: &m7 {a: *m6, b: *m6}
m8: &m8 {a: *m7, b: *m7}
m9: &m9 {a: *m8, b: *m8}
m10: &m10 {a: *m9, b: *m9}
m11: &m11 {a: *m10, b: *m10}
m12: &m12 {a: *m11, b: *m11}
m13: &m13 {a: *m12, b: *m12}
m14: &m14 {a: *m13, b: *m13}
m15: &m15 {a: *m14, b: *m14}
m16: &m16 {a: *m15, b: *m15}
m17: &m17 {a: *m16, b: *m16}
m18: &m18 {a: *m17, b: *m17}
m19: &m19 {a: *m18, b: *m18}
m20: &m20 {a: *m19, b: *m19}
m21: &m21 {a: *m20, b: *m20}
m22: &m22 {a: *m21, b: *m21}
m23: &m23 {a: *m22, b: *m22}
m24: &m24 {a: *m23, b: *m23}
sonar: *m24
