# fkref as a pre-commit hook, for robot-description repositories: every model file a
# commit touches is checked against every installed engine (one summary line each);
# the commit stops if an engine disagrees, fails to load it, or it cannot be read.
- id: fkref-check
  name: fkref check (robot kinematics)
  description: every changed URDF, xacro, MJCF and SDFormat model against every installed engine
  entry: fkref check
  language: python
  additional_dependencies: ["fkref[engines]"]
  files: \.(urdf|xacro|sdf|mjcf)$
  pass_filenames: true
  require_serial: true
