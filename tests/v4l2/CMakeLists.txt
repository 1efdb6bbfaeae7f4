# V4L2 capture against the fake UVC camera, the fake's own V4L2 rules, and the settings file.
naoloop_test(v4l2_tests
  SOURCES capture_test.cpp fake_uvc_camera_test.cpp camera_settings_test.cpp
  LIBS naoloop_v4l2
  LABELS unit v4l2)
