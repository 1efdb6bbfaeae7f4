# The platform every system builds on: utilities, configuration files, joint names, kinematics, DDS, recording,
# Foxglove-native messages, security, plot, launching processes.
add_subdirectory(util)
add_subdirectory(config)
add_subdirectory(robot)
add_subdirectory(kinematics)
add_subdirectory(dds)
add_subdirectory(recording)
add_subdirectory(foxglove)
add_subdirectory(foxglove_ws)
add_subdirectory(security)
add_subdirectory(plot)
add_subdirectory(launch)
