naoloop_test(plot_tests
  SOURCES plot_test.cpp
  LIBS naoloop_plot
  LABELS unit plot)
