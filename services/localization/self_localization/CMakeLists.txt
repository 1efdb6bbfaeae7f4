add_library(naoloop_self_localization_app STATIC localization_app.cpp localization_wire.cpp odometry_track.cpp)
target_compile_options(naoloop_self_localization_app PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_self_localization_app PUBLIC ${CMAKE_SOURCE_DIR}/services/localization)
target_link_libraries(naoloop_self_localization_app PUBLIC naoloop_dds naoloop_self_locator naoloop_ball_filter naoloop_util
                      PRIVATE nlohmann_json::nlohmann_json)

add_executable(naoloop-localization main.cpp)
target_compile_options(naoloop-localization PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop-localization PRIVATE naoloop_self_localization_app CLI11::CLI11)
