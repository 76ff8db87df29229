# the services: one process per friendly robot, the monitor, the teleop
picket_add_parts(common robot monitor teleop probe ros2_bridge recorder)
