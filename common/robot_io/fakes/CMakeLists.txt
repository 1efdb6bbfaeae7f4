# Test doubles of the robot's interfaces, no DDS: a UVC camera behind v4l2's DeviceIo, the robots
# behind a fake LoLA socket and the socket side. Linked by the tests and `naoloop fake-lola`
# (services/robot/sensing: naoloop_sensing_fakes), never by a production library.
naoloop_library(naoloop_robot_io_fakes
  SOURCES fake_uvc_camera.cpp
  PUBLIC_LIBS naoloop_v4l2)
if(TARGET naoloop_lola)
  target_sources(naoloop_robot_io_fakes PRIVATE fake_lola_robots.cpp fake_lola_server.cpp lola_port.cpp)
  target_link_libraries(naoloop_robot_io_fakes PUBLIC naoloop_lola naoloop_rig naoloop_calibration_data naoloop_util
                        PRIVATE naoloop_offsets nlohmann_json::nlohmann_json)
  # The physics NAO behind the socket (--physics) when common/motion/physics is in the tree.
  if(TARGET naoloop_physics)
    target_link_libraries(naoloop_robot_io_fakes PUBLIC naoloop_physics)
    target_compile_definitions(naoloop_robot_io_fakes PUBLIC NAOLOOP_HAVE_PHYSICS)
  endif()
endif()
