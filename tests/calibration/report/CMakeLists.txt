# The calibration report library on synthetic samples with rendered images, and the station's
# storage of what the report reads (each sample's image, the offsets before the session).
naoloop_test(report_tests
  SOURCES report_test.cpp session_images_test.cpp
  LIBS naoloop_report naoloop_vision naoloop_station opencv_imgcodecs opencv_calib3d
  LABELS unit report)
