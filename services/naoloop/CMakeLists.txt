# The `naoloop` user tool: main.cpp on one command library per system, each adding its commands with
# add_<system>_commands(app, exit_code) (<system>/<system>_commands.h). Commands only: what they run
# lives in the libraries of common/ and services/ (README.md).

# command.h: exit codes every command returns.
add_library(naoloop_command_base INTERFACE)
target_include_directories(naoloop_command_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(naoloop_command_base INTERFACE naoloop_util CLI11::CLI11 nlohmann_json::nlohmann_json)

# naoloop_<system>_commands(SOURCES ... LIBS ...): the command library of one system.
function(naoloop_command_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${NAOLOOP_WARNINGS})
  target_link_libraries(${name} PUBLIC naoloop_command_base ${ARG_LIBS})
endfunction()

add_subdirectory(platform)     # bag, bench-dds, echo, fk, record, replay, security, topics
add_subdirectory(robot)        # fake-lola
add_subdirectory(calibration)  # bench-accuracy, calibrate, demo, detect, observe, offsets, plan-poses, sim-render, solve
add_subdirectory(motion)       # bench-loop, bench-stability, demo-walk, physics-model, push, tune-balance
add_subdirectory(team)         # bench-team, game-controller, sim-team
add_subdirectory(localization) # bench-localization, bench-features

# The whole command tree (command.h): what main() parses and what tests/cli walks.
add_library(naoloop_commands STATIC command.cpp)
target_compile_options(naoloop_commands PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop_commands PUBLIC naoloop_platform_commands naoloop_robot_commands
                      naoloop_calibration_commands naoloop_motion_commands naoloop_team_commands
                      naoloop_localization_commands)

add_executable(naoloop main.cpp)
target_compile_options(naoloop PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop PRIVATE naoloop_commands)
add_dependencies(naoloop naoloop-team)  # sim-team and bench-team start it from beside naoloop
# sim-match starts every robot's software from beside naoloop.
add_dependencies(naoloop naoloop-sensing naoloop-field-features naoloop-localization naoloop-stability naoloop-behaviour)
