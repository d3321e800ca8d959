"""Kinematics on a `fkref.model`: forward kinematics (plain, NumPy, compiled), link
Jacobians, the centre of mass, closed-loop constraints, the threads policy, overflow
detection and error metrics. Nothing here reads a file."""
