# The stability control service; needs the walking engine and the balance controllers.
add_library(naoloop_stability_control_app STATIC stability_app.cpp frame_assembler.cpp request_schedule.cpp service_config.cpp)
target_compile_options(naoloop_stability_control_app PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_stability_control_app PUBLIC ${CMAKE_SOURCE_DIR}/services)
target_link_libraries(naoloop_stability_control_app PUBLIC naoloop_dds naoloop_walk naoloop_walk_engines naoloop_stability naoloop_kinematics naoloop_config naoloop_util)

add_executable(naoloop-stability main.cpp)
target_compile_options(naoloop-stability PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop-stability PRIVATE naoloop_stability_control_app CLI11::CLI11)

# The client side of the motion loop, for the commands that drive it (demo-walk, bench-loop, push):
# walk requests, pushes, the raw Fast DDS round trip of its payload (motion_loop_run.h, push_sender.h).
add_library(naoloop_motion_loop STATIC motion_loop_run.cpp push_sender.cpp)
target_compile_options(naoloop_motion_loop PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_motion_loop PUBLIC ${CMAKE_SOURCE_DIR}/services)
target_link_libraries(naoloop_motion_loop PUBLIC naoloop_dds naoloop_robot naoloop_launch naoloop_util)
