"""xacro files, expanded by the ROS xacro processor itself (`expand`)."""
