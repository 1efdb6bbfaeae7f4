naoloop_test(util_tests SOURCES util_test.cpp bounded_file_test.cpp exit_codes_test.cpp integer_text_test.cpp cli_numbers_test.cpp stop_signal_test.cpp
  LIBS naoloop_util LABELS unit util)
