# Fails unless `ctest -N -L LABEL` in BUILD_DIR lists at least one test: a label after the first
# of naoloop_test(... LABELS ...) must select its tests.
execute_process(COMMAND ${CTEST} --test-dir ${BUILD_DIR} -N -L ${LABEL} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ctest -N -L ${LABEL} failed (${rc}):\n${out}")
endif()
if(NOT out MATCHES "Total Tests: [1-9]")
  message(FATAL_ERROR "no test carries the label '${LABEL}' (only the first label of each test was applied?):\n${out}")
endif()
