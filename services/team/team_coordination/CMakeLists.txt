# Needs common/team/core (naoloop_team).
if(NOT TARGET naoloop_team)
  return()
endif()
add_library(naoloop_team_coordination_app STATIC team_app.cpp game_controller_link.cpp team_bridge.cpp
            teammate_table.cpp team_wire.cpp)
target_compile_options(naoloop_team_coordination_app PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_team_coordination_app PUBLIC ${CMAKE_SOURCE_DIR}/services)
target_link_libraries(naoloop_team_coordination_app PUBLIC naoloop_dds naoloop_spl naoloop_team naoloop_util PRIVATE nlohmann_json::nlohmann_json)

add_executable(naoloop-team main.cpp)
target_compile_options(naoloop-team PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop-team PRIVATE naoloop_team_coordination_app CLI11::CLI11)
