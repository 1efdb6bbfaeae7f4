naoloop_test(sensing_integration_tests
  SOURCES sensing_integration_test.cpp offsets_integration_test.cpp
  LIBS naoloop_util naoloop_dds naoloop_wire naoloop_offsets nlohmann_json::nlohmann_json
  LABELS integration)
# The processes under test must be built first.
add_dependencies(sensing_integration_tests naoloop naoloop-sensing)

naoloop_test(station_integration_tests
  SOURCES station_integration_test.cpp demo_watch_test.cpp station_ownership_test.cpp
  LIBS naoloop_util nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(station_integration_tests naoloop naoloop-sensing naoloop-marker-detection naoloop-calibration-solver)

# Across hosts: robot and station in two network namespaces (needs root; skipped otherwise).
naoloop_test(netns_integration_tests
  SOURCES netns_integration_test.cpp netns.cpp
  LIBS naoloop_util naoloop_calibration naoloop_rig nlohmann_json::nlohmann_json
  LABELS integration netns)
add_dependencies(netns_integration_tests naoloop naoloop-sensing naoloop-marker-detection naoloop-calibration-solver)

naoloop_test(report_integration_tests
  SOURCES report_integration_test.cpp
  LIBS naoloop_util nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(report_integration_tests naoloop naoloop-sensing naoloop-marker-detection naoloop-calibration-solver)

# Two robots at once, a late robot, a robot and a station killed mid-session, a robot whose command
# reader matches after the station's first command (real processes).
naoloop_test(station_recovery_tests
  SOURCES station_recovery_test.cpp
  LIBS naoloop_util naoloop_dds naoloop_offsets nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(station_recovery_tests naoloop naoloop-sensing naoloop-marker-detection naoloop-calibration-solver)

# Bad input exits 2 and names the file or flag, for every tool and service (real processes).
naoloop_test(bad_input_tests
  SOURCES bad_input_test.cpp
  LABELS integration)
add_dependencies(bad_input_tests naoloop naoloop-sensing naoloop-marker-detection naoloop-calibration-solver
                 naoloop-team naoloop-behaviour)

# The motion loop: physics sensing, the stability service, demo-walk and bench-loop (real processes).
naoloop_test(motion_loop_integration_tests
  SOURCES motion_loop_test.cpp
  LIBS naoloop_util naoloop_dds nlohmann_json::nlohmann_json
  LABELS integration dds)
add_dependencies(motion_loop_integration_tests naoloop naoloop-sensing naoloop-stability)

# The team coordination over UDP on 127.0.0.1 and DDS: GameController, hostile packets, five
# processes in the team simulation (real processes).
naoloop_test(team_integration_tests
  SOURCES team_integration_test.cpp
  LIBS naoloop_util naoloop_dds naoloop_spl naoloop_team_sim nlohmann_json::nlohmann_json
  LABELS integration dds team)
add_dependencies(team_integration_tests naoloop naoloop-team)

# The benchmarks' --quick forms (bench-loop, bench-team): their JSON interface and machine-independent
# properties; the figures are the benchmarks' to print (real processes).
naoloop_test(benchmark_quick_integration_tests
  SOURCES benchmark_quick_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS integration dds)
add_dependencies(benchmark_quick_integration_tests naoloop naoloop-sensing naoloop-stability naoloop-team)

# naoloop-localization as a process: a simulated walk's odometry and field features in, the pose out
# (DDS, domain 217).
naoloop_test(localization_integration_tests
  SOURCES localization_integration_test.cpp
  LIBS naoloop_dds naoloop_self_locator naoloop_percept_sim naoloop_feature_detection_app naoloop_util
       nlohmann_json::nlohmann_json
  LABELS integration dds localization)
add_dependencies(localization_integration_tests naoloop-localization)

# naoloop-behaviour as a process: a pose, a team decision and PLAYING in, walk requests out; stale
# input stands (DDS, domain 43).
naoloop_test(behaviour_integration_tests
  SOURCES behaviour_integration_test.cpp
  LIBS naoloop_dds naoloop_util nlohmann_json::nlohmann_json
  LABELS integration dds behaviour)
add_dependencies(behaviour_integration_tests naoloop-behaviour)

# naoloop game-controller: the half script's packets on 127.0.0.1, parsed as a robot parses them.
naoloop_test(game_controller_integration_tests
  SOURCES game_controller_integration_test.cpp
  LIBS naoloop_spl naoloop_util
  LABELS integration team)
add_dependencies(game_controller_integration_tests naoloop)

# naoloop sim-match: two robots, each with its own real processes, for a short bounded match; one
# robot calibrated by the station before kick-off.
naoloop_test(sim_match_integration_tests
  SOURCES sim_match_integration_test.cpp
  LIBS naoloop_recording nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(sim_match_integration_tests naoloop naoloop-sensing naoloop-field-features naoloop-localization
                 naoloop-team naoloop-stability naoloop-behaviour naoloop-marker-detection
                 naoloop-calibration-solver)
