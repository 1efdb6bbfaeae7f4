naoloop_test(camera_tests
  SOURCES camera_test.cpp
  LIBS naoloop_camera opencv_core opencv_calib3d
  LABELS unit camera)
