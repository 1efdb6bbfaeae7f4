naoloop_test(localization_field_render_tests
  SOURCES field_renderer_test.cpp
  LIBS naoloop_field_render naoloop_util LABELS unit localization)
