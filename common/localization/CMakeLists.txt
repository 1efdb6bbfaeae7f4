# The localization system: the field model, percepts with their ground covariance, the percept
# simulator of the benchmarks, the AMCL filter and the benchmark that compares it (no DDS).
add_subdirectory(field)
add_subdirectory(percepts)
add_subdirectory(percept_sim)
add_subdirectory(field_render)
add_subdirectory(field_features)
add_subdirectory(feature_bench)
add_subdirectory(amcl)
add_subdirectory(ball_filter)
add_subdirectory(self_locator)
add_subdirectory(mrpt_mcl)
add_subdirectory(localization_bench)
