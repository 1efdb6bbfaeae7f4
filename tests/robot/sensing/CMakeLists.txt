# The sensing service's physics-backend logic without DDS: the joint safety path, loop statistics,
# the ground truth summary.
naoloop_test(sensing_tests
  SOURCES joint_safety_test.cpp loop_stats_test.cpp
  LIBS naoloop_sensing_app
  LABELS unit)

# Two applications in one process stop one by one (each owns its stop signal); the robot backend
# chosen by name. DDS inside the test process only.
naoloop_test(sensing_app_tests
  SOURCES sensing_app_test.cpp
  LIBS naoloop_sensing_app naoloop_marker_detection_app
  LABELS unit dds sensing)

# The physics backend's field camera images, read by the field feature service: DDS inside the test
# process only (domain 197).
naoloop_test(sensing_field_images_tests
  SOURCES physics_field_images_test.cpp
  LIBS naoloop_sensing_app naoloop_feature_detection_app
  LABELS unit dds sensing localization)

# The LoLA backend's pose executor: speeds, the approach point, settling (no socket, no DDS).
naoloop_test(pose_executor_tests
  SOURCES pose_executor_test.cpp
  LIBS naoloop_sensing_lola
  LABELS unit sensing)
