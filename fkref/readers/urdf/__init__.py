"""The URDF reader (`reader`): strict, every error one line naming the element."""
