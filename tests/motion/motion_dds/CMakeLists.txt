# The motion loop's DDS tools: pushes (schedule, message, the physics backend over DDS), the
# stability service's controller by name and config file, demo-walk's recording and `bag plot`.
naoloop_test(motion_dds_tests
  SOURCES push_schedule_test.cpp push_command_test.cpp field_path_test.cpp service_config_test.cpp
  LIBS naoloop_sensing_app naoloop_stability_control_app naoloop_motion_loop naoloop_dds naoloop_util nlohmann_json::nlohmann_json
  LABELS unit)

# Real processes on DDS domains 180-184.
naoloop_test(motion_dds_integration_tests
  SOURCES motion_dds_integration_test.cpp
  LIBS naoloop_stability naoloop_dds naoloop_util nlohmann_json::nlohmann_json
  LABELS integration dds)
add_dependencies(motion_dds_integration_tests naoloop naoloop-sensing naoloop-stability)

# naoloop-stability's odometry by engine (domain 213).
naoloop_test(motion_odometry_tests
  SOURCES odometry_test.cpp
  LIBS naoloop_dds naoloop_util
  LABELS integration dds)
add_dependencies(motion_odometry_tests naoloop-stability)
