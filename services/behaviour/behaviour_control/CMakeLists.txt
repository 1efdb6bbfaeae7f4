add_library(naoloop_behaviour_control_app STATIC behaviour_app.cpp behaviour_wire.cpp)
target_compile_options(naoloop_behaviour_control_app PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_behaviour_control_app PUBLIC ${CMAKE_SOURCE_DIR}/services/behaviour)
target_link_libraries(naoloop_behaviour_control_app PUBLIC naoloop_dds naoloop_behaviour naoloop_util
                      PRIVATE naoloop_team nlohmann_json::nlohmann_json)

add_executable(naoloop-behaviour main.cpp)
target_compile_options(naoloop-behaviour PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop-behaviour PRIVATE naoloop_behaviour_control_app CLI11::CLI11)
