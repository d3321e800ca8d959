"""The MJCF reader: `reader` (the model, as MuJoCo compiles it), `bodies` (the body
tree), `xml` (elements, defaults, includes), `rotations` (MJCF's orientation forms)."""
