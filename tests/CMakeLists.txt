include(GoogleTest)

# Every test binary that starts no processes and no DDS participants (labels other than
# integration, netns and dds): what the sanitizer job of deploy/setup.sh builds and runs.
add_custom_target(naoloop_unit_tests)

# What the tests that start the project's programs share (support/process_helpers.h): linked into
# every test by naoloop_test().
add_library(naoloop_test_support STATIC support/process_helpers.cpp)
target_compile_options(naoloop_test_support PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(naoloop_test_support PUBLIC naoloop_util nlohmann_json::nlohmann_json)

# naoloop_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l]) adds a GoogleTest executable run by ctest.
# Names: <area>_tests for a library's tests in one process, <area>_cli_tests and
# <area>_integration_tests for tests that start the project's executables. Labels: the kind first,
# `unit` (one process, no DDS peers outside it) or `integration` (real processes; `netns` as well when
# it needs root for network namespaces), then the area: `ctest -L unit` runs the fast suite.
function(naoloop_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  list(GET ARG_LABELS 0 kind)
  if(NOT kind STREQUAL "unit" AND NOT kind STREQUAL "integration")
    message(FATAL_ERROR "naoloop_test(${name}): the first label must be unit or integration, got '${kind}'")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_options(${name} PRIVATE ${NAOLOOP_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
      NAOLOOP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" NAOLOOP_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} naoloop_test_support GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  # Every label on every discovered test: gtest_discover_tests writes PROPERTIES unquoted into its
  # script, so a list there would keep only the first label (ctest -L dds / -LE netns would miss
  # them). A script run after the discovered tests are defined sets the whole list.
  set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${label_script}
       "foreach(test IN LISTS ${name}_TESTS)\n  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${ARG_LABELS}\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
  if(NOT ARG_LABELS MATCHES "integration|netns|dds")
    add_dependencies(naoloop_unit_tests ${name})
  endif()
endfunction()

# The tests of each system sit in a folder of that system (tests/calibration/core, ...), beside the
# tests of the whole (cli, deploy, format, fuzz, integration, structure): every folder with a
# CMakeLists.txt, one or two levels down.
function(naoloop_add_test_folders parent)
  file(GLOB children LIST_DIRECTORIES true ${parent}/*)
  foreach(dir ${children})
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    elseif(IS_DIRECTORY ${dir} AND parent STREQUAL CMAKE_CURRENT_SOURCE_DIR)
      naoloop_add_test_folders(${dir})
    endif()
  endforeach()
endfunction()
naoloop_add_test_folders(${CMAKE_CURRENT_SOURCE_DIR})
