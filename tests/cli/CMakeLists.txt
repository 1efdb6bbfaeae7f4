# Every numeric flag of every program refuses NaN, infinity and integers its type cannot hold: the
# naoloop command tree walked in the test's process (the executable's own objects), and every
# executable run as a process.
set(NAOLOOP_SERVICE_EXECUTABLES naoloop-sensing naoloop-marker-detection naoloop-calibration-solver naoloop-stability
    naoloop-team naoloop-field-features naoloop-behaviour)
naoloop_test(cli_numeric_flags_tests
  SOURCES numeric_flags_test.cpp
  LIBS naoloop_commands
  LABELS integration cli)
string(REPLACE ";" "," NAOLOOP_SERVICE_LIST "${NAOLOOP_SERVICE_EXECUTABLES}")
target_compile_definitions(cli_numeric_flags_tests PRIVATE NAOLOOP_SERVICES="${NAOLOOP_SERVICE_LIST}")
add_dependencies(cli_numeric_flags_tests naoloop ${NAOLOOP_SERVICE_EXECUTABLES})

# The commands that wait end on SIGINT with what they have.
naoloop_test(cli_interrupt_tests
  SOURCES interrupt_test.cpp
  LIBS naoloop_util
  LABELS integration cli dds)
add_dependencies(cli_interrupt_tests naoloop)
