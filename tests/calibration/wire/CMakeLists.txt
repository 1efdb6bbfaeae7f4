# Wire <-> domain conversions (common/calibration/wire) without a participant.
naoloop_test(wire_tests
  SOURCES camera_codec_test.cpp
  LIBS naoloop_wire opencv_imgcodecs
  LABELS unit wire)
