# The filter's parts (unit) and the filter on the benchmark's simulated worlds (unit: one process,
# a few seconds of simulated walking each).
naoloop_test(localization_amcl_tests
  SOURCES kld_sampling_test.cpp measurement_model_test.cpp pose_estimate_test.cpp amcl_test.cpp
          shared_angle_estimator_test.cpp side_choice_test.cpp team_ball_test.cpp
  LIBS naoloop_amcl naoloop_localization_bench naoloop_util LABELS unit localization)
