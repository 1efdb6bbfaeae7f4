# V4L2 capture against the fake UVC camera, the fake's own V4L2 rules, and the settings file.
naoloop_test(v4l2_tests
  SOURCES capture_test.cpp fake_uvc_camera_test.cpp camera_settings_test.cpp
  LIBS naoloop_v4l2 naoloop_robot_io_fakes
  LABELS unit v4l2)

# naoloop-sensing --cameras v4l2 without a usable device (real processes; domain 190).
naoloop_test(v4l2_cli_tests
  SOURCES sensing_cameras_cli_test.cpp
  LABELS integration v4l2)
add_dependencies(v4l2_cli_tests naoloop-sensing naoloop)

# The sensing service's V4L2 cameras over the fake camera (no DDS participant).
naoloop_test(v4l2_sensing_tests
  SOURCES v4l2_cameras_test.cpp
  LIBS naoloop_sensing_app naoloop_robot_io_fakes
  LABELS unit v4l2)
