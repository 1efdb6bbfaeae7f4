add_library(naoloop_sensing_app STATIC sensing_app.cpp sim_camera.cpp robot_id_guard.cpp joint_safety.cpp
    loop_stats.cpp truth_summary.cpp v4l2_cameras.cpp robot_calibration_link.cpp sample_publisher.cpp
    sim_camera_stream.cpp calibration_command.cpp)
target_compile_options(naoloop_sensing_app PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_sensing_app PUBLIC ${CMAKE_SOURCE_DIR}/services)
target_link_libraries(naoloop_sensing_app PUBLIC naoloop_dds naoloop_wire naoloop_offsets naoloop_calibration_data naoloop_rig naoloop_vision naoloop_v4l2 naoloop_util)

# The physics backend (a MuJoCo NAO).
target_sources(naoloop_sensing_app PRIVATE physics_backend.cpp)
target_link_libraries(naoloop_sensing_app PUBLIC naoloop_physics)
target_compile_definitions(naoloop_sensing_app PUBLIC NAOLOOP_HAVE_PHYSICS)

# The LoLA backend (a NAO V6, or naoloop fake-lola).
target_sources(naoloop_sensing_app PRIVATE lola_backend.cpp pose_executor.cpp fake_lola.cpp fake_lola_robots.cpp)
target_link_libraries(naoloop_sensing_app PUBLIC naoloop_lola)
target_compile_definitions(naoloop_sensing_app PUBLIC NAOLOOP_HAVE_LOLA)

add_executable(naoloop-sensing main.cpp)
target_compile_options(naoloop-sensing PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop-sensing PRIVATE naoloop_sensing_app CLI11::CLI11)

# Pushes on the simulated robot (naoloop/push_command): every backend has the subscriber.
target_sources(naoloop_sensing_app PRIVATE push_schedule.cpp push_subscriber.cpp)
