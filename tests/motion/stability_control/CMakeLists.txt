# The stability service's DDS-free parts: joining a sensor frame, the walk request schedule.
naoloop_test(stability_control_tests
  SOURCES frame_assembler_test.cpp request_schedule_test.cpp
  LIBS naoloop_stability_control_app
  LABELS unit)
