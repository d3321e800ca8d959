"""Reading model files: the shared XML leaf (`xml`, `numbers`, `lint`), one folder per
format (`urdf`, `mjcf`, `sdf`, `xacro`), and the dispatch above them that none of them
imports (`formats`: which reader; `source`: a file read once; `folder`: a folder's
models; `trajectory`: motion clips)."""
