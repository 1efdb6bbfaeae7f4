# deploy/robot/install.sh into a temporary directory standing in for the robot's root (real
# processes, no DDS): files, modes, the environment file, the units' syntax, ldd's missing libraries.
add_library(naoloop_deploy_fixture_lib SHARED fixture_lib.cpp)
set_target_properties(naoloop_deploy_fixture_lib PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/deploy_fixture)
add_executable(naoloop_deploy_needs_library needs_library.cpp)
target_link_libraries(naoloop_deploy_needs_library PRIVATE naoloop_deploy_fixture_lib)
set_target_properties(naoloop_deploy_needs_library PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/deploy_fixture SKIP_BUILD_RPATH ON)

naoloop_test(deploy_tests
  SOURCES install_test.cpp
  LABELS integration deploy)
target_compile_definitions(deploy_tests PRIVATE
    NAOLOOP_DEPLOY_FIXTURE="$<TARGET_FILE:naoloop_deploy_needs_library>")
add_dependencies(deploy_tests naoloop-sensing naoloop-marker-detection naoloop-stability naoloop-team
    naoloop_deploy_needs_library)
