# The platform every system builds on: utilities, configuration files, joint names, kinematics, DDS, recording, security, plot.
add_subdirectory(util)
add_subdirectory(config)
add_subdirectory(robot)
add_subdirectory(kinematics)
add_subdirectory(dds)
add_subdirectory(recording)
add_subdirectory(security)
add_subdirectory(plot)
