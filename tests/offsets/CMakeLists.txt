naoloop_test(offsets_tests SOURCES offsets_test.cpp LIBS naoloop_offsets LABELS unit)
