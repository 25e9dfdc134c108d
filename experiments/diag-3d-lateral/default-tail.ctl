# evobiped controller v1
f0 = 0.0
f2 = 0.0
f4 = 0.0
f6 = 0.0
f8 = 0.0
f10 = 0.0
f12 = 0.0
f14 = 0.0
f16 = 0.0
f18 = 0.0
f20 = 0.0
f22 = 0.0

[initial]
forward_speed = 0.3
