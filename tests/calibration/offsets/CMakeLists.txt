naoloop_test(offsets_tests SOURCES offsets_test.cpp offsets_crash_test.cpp wear_history_test.cpp LIBS naoloop_offsets LABELS unit offsets)
