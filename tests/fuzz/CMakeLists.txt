# libFuzzer targets, one per parser of outside input (built with -DNAOLOOP_FUZZ=ON and clang; see
# README.md). Each links the library that owns its parser; run_fuzz.sh runs them all for a while.
if(NOT NAOLOOP_FUZZ)
  return()
endif()

add_custom_target(naoloop_fuzz_targets)

# naoloop_fuzz_target(NAME LIBS lib...) builds NAME.cpp as bin/fuzz/NAME.
function(naoloop_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/fuzz)
  target_compile_options(${name} PRIVATE ${NAOLOOP_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(naoloop_fuzz_targets ${name})
  # Every seed must pass: a regression test of each target on its committed corpus.
  add_test(NAME fuzz_seeds_${name} COMMAND ${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_seeds_${name} PROPERTIES LABELS fuzz)
endfunction()

naoloop_fuzz_target(fuzz_samples_json LIBS naoloop_calibration_data)
naoloop_fuzz_target(fuzz_settings_yaml LIBS naoloop_calibration_data)
naoloop_fuzz_target(fuzz_pose_yaml LIBS naoloop_pose_planning)
naoloop_fuzz_target(fuzz_camera_yaml LIBS naoloop_camera)
naoloop_fuzz_target(fuzz_board_yaml LIBS naoloop_camera)
naoloop_fuzz_target(fuzz_detector_settings_yaml LIBS naoloop_vision)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)  # urdfdom's parser, run on guarded text
naoloop_fuzz_target(fuzz_urdf LIBS naoloop_kinematics naoloop_config PkgConfig::TINYXML)
naoloop_fuzz_target(fuzz_offsets_yaml LIBS naoloop_offsets)
naoloop_fuzz_target(fuzz_mcap_reader LIBS naoloop_recording)
naoloop_fuzz_target(fuzz_mcap_recover LIBS naoloop_recording)
naoloop_fuzz_target(fuzz_camera_image LIBS naoloop_wire)
naoloop_fuzz_target(fuzz_image_file LIBS naoloop_vision)

# Not a fuzz target: writes the committed binary seeds (see make_fuzz_seeds.cpp).
add_executable(make_fuzz_seeds make_fuzz_seeds.cpp)
target_compile_options(make_fuzz_seeds PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(make_fuzz_seeds PRIVATE naoloop_recording naoloop_offsets naoloop_vision)

# The league's packet parsers (common/team/spl); make_spl_fuzz_seeds writes their committed seeds.
naoloop_fuzz_target(fuzz_game_control LIBS naoloop_spl)
naoloop_fuzz_target(fuzz_team_message LIBS naoloop_spl)
add_executable(make_spl_fuzz_seeds make_spl_fuzz_seeds.cpp)
target_compile_options(make_spl_fuzz_seeds PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(make_spl_fuzz_seeds PRIVATE naoloop_spl)

# naoloop view's inputs: clients' messages (common/platform/foxglove_ws) and samples from the wire
# converted to native messages (common/platform/foxglove); make_foxglove_fuzz_seeds writes the
# converter's committed seeds.
naoloop_fuzz_target(fuzz_foxglove_client LIBS naoloop_foxglove_ws)
naoloop_fuzz_target(fuzz_native_converter LIBS naoloop_foxglove)
add_executable(make_foxglove_fuzz_seeds make_foxglove_fuzz_seeds.cpp)
target_compile_options(make_foxglove_fuzz_seeds PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(make_foxglove_fuzz_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(make_foxglove_fuzz_seeds PRIVATE naoloop_recording naoloop_dds)
