# Tool: one stability experiment run and its metrics (tests/stability_experiments/README.md).
add_executable(stability_probe stability_probe.cpp)
set_target_properties(stability_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
target_compile_options(stability_probe PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(stability_probe PRIVATE naoloop_stability_experiments)
