naoloop_test(localization_field_tests
  SOURCES field_dimensions_test.cpp field_model_test.cpp
  LIBS naoloop_field naoloop_util LABELS unit localization)
