naoloop_test(localization_percepts_tests
  SOURCES ground_camera_test.cpp ground_jacobians_test.cpp covariance_model_test.cpp percept_models_file_test.cpp
  LIBS naoloop_percepts naoloop_util LABELS unit localization)
