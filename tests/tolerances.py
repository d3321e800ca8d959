"""Tolerances of the reference's own tests, each stated once with its reason."""

# A handful of float64 operations on values of order 1: a few ulp (2.2e-16) each.
CLOSED_FORM = 1e-12
# sin and cos of the compiled kernel (fkref.kinematics.compiled._sincos) against the C library's: each
# is within an ulp of the exact value, which is at most 1 in magnitude (an ulp below 1 is
# 2**-53), so the two differ by at most 2 * 2**-53.
SINCOS = 2.0**-52
# Two float64 evaluations of the same kinematics on generated trees (<= 8 links, origins
# <= 1 m, prismatic travel <= 3 m): rounding grows with depth, far below this.
CONSISTENCY = 1e-10
# Joint values recovered from poses (angles from atan2, quaternions): conditioning of
# atan2 and of the quaternion extraction costs a few more digits.
RECOVERY = 1e-8
# The rotation metric must be good to a few ulp of pi at every angle.
METRIC = 1e-14
