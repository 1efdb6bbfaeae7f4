# The field feature service in this process: it reads rendered camera images with the robot's joint
# state and offsets and publishes what it found. DDS inside the test process only (domain 196).
naoloop_test(feature_detection_app_tests
  SOURCES feature_detection_app_test.cpp
  LIBS naoloop_feature_detection_app naoloop_field_render naoloop_util
  LABELS unit dds localization)

# Which foot carries the robot, and each image's sensor samples by stamp (no DDS).
naoloop_test(feature_detection_unit_tests
  SOURCES believed_camera_test.cpp
  LIBS naoloop_feature_detection_app naoloop_util
  LABELS unit localization)
