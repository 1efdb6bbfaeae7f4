# The simulated match's DDS side (README.md): the match world's cameras on DDS.
add_library(naoloop_match_sim STATIC world_image_publisher.cpp)
target_compile_options(naoloop_match_sim PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_match_sim PUBLIC ${CMAKE_SOURCE_DIR}/services)
target_link_libraries(naoloop_match_sim PUBLIC naoloop_match_world_cameras naoloop_match_world naoloop_dds naoloop_util)

# One simulated match (match_run.h): the world, each robot's processes, the team, the judge, and the
# calibration station before kick-off (match_calibration.h).
add_library(naoloop_match_run STATIC match_run.cpp match_processes.cpp match_team.cpp match_judge.cpp
            match_plots.cpp match_calibration.cpp match_referee.cpp)
target_compile_options(naoloop_match_run PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop_match_run PUBLIC naoloop_match_sim naoloop_match_world_lola naoloop_team_coordination_app
                      naoloop_team_sim naoloop_launch naoloop_plot naoloop_station_output nlohmann_json::nlohmann_json)
