# naoloop-sensing: one library per robot backend (robot_backend.h), each linking only what its
# robot needs, over the parts they share; the executable links the backends of this build and no
# test double (the fakes: naoloop_sensing_fakes, common/robot_io/fakes).

# What every backend shares: the robot-id check, the one safety path, the sample publisher, the
# calibration link and commands, pushes, the loop figures, the V4L2 cameras.
add_library(naoloop_sensing_core STATIC robot_id_guard.cpp joint_safety.cpp loop_stats.cpp
    robot_calibration_link.cpp sample_publisher.cpp calibration_command.cpp push_schedule.cpp
    push_subscriber.cpp v4l2_cameras.cpp)
target_compile_options(naoloop_sensing_core PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_sensing_core PUBLIC ${CMAKE_SOURCE_DIR}/services)
target_link_libraries(naoloop_sensing_core PUBLIC naoloop_dds naoloop_wire naoloop_offsets naoloop_v4l2 naoloop_util)

# sim: the calibration template's robot and its rendered cameras (also the fake LoLA's cameras).
add_library(naoloop_sensing_sim STATIC sim_backend.cpp sim_camera.cpp sim_camera_stream.cpp)
target_compile_options(naoloop_sensing_sim PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop_sensing_sim PUBLIC naoloop_sensing_core naoloop_calibration_data naoloop_rig naoloop_vision)

# The backend selection and the application, over the backends of this build.
add_library(naoloop_sensing_app STATIC sensing_app.cpp robot_backend.cpp)
target_compile_options(naoloop_sensing_app PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop_sensing_app PUBLIC naoloop_sensing_sim)

# physics: a MuJoCo NAO.
# Its cameras see the SPL field (the field renderer), through the template rig's hidden offsets.
add_library(naoloop_sensing_physics STATIC physics_backend.cpp truth_summary.cpp field_camera.cpp)
target_compile_options(naoloop_sensing_physics PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop_sensing_physics PUBLIC naoloop_sensing_sim naoloop_physics naoloop_field_render
                      naoloop_rig naoloop_kinematics)
target_link_libraries(naoloop_sensing_app PUBLIC naoloop_sensing_physics)
target_compile_definitions(naoloop_sensing_app PUBLIC NAOLOOP_HAVE_PHYSICS)

# lola: a NAO V6 (or naoloop fake-lola) behind LoLA's socket.
add_library(naoloop_sensing_lola STATIC lola_backend.cpp pose_executor.cpp)
target_compile_options(naoloop_sensing_lola PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop_sensing_lola PUBLIC naoloop_sensing_core naoloop_lola)
target_link_libraries(naoloop_sensing_app PUBLIC naoloop_sensing_lola)
target_compile_definitions(naoloop_sensing_app PUBLIC NAOLOOP_HAVE_LOLA)

# The fake LoLA's DDS side (`naoloop fake-lola --sim` publishes the camera images): a test double,
# linked by the naoloop command and the tests, not by naoloop-sensing.
add_library(naoloop_sensing_fakes STATIC fake_lola.cpp)
target_compile_options(naoloop_sensing_fakes PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop_sensing_fakes PUBLIC naoloop_sensing_sim naoloop_robot_io_fakes)

add_executable(naoloop-sensing main.cpp)
target_compile_options(naoloop-sensing PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop-sensing PRIVATE naoloop_sensing_app CLI11::CLI11)
