# motid eval config: the 5-spherical-joint arm of the CMTM paper (Sec. V) at a moving state.
# Each spherical joint has 3 coordinates (a rotation vector), so q, qd and qdd have 15 entries,
# joint 1 first. Options on the command line override these values.
model: spherical5
q:   [0.30, -0.20, 0.10,   0.00, 0.40, 0.00,   -0.20, 0.10, 0.30,   0.10, 0.00, -0.40,   0.20, 0.20, 0.00]
qd:  [0.50, 0.00, -0.30,   0.20, 0.60, 0.10,    0.00, -0.40, 0.20,  0.30, 0.10, 0.00,   -0.20, 0.00, 0.50]
qdd: [1.00, -0.50, 0.00,   0.00, 0.80, -0.20,   0.40, 0.00, 0.60,  -0.30, 0.20, 0.10,    0.00, 0.50, -0.40]
format: table
