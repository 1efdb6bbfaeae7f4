# Adaptive Monte Carlo localization on the field (Eigen only, no DDS).
naoloop_library(naoloop_amcl
  SOURCES amcl.cpp association_grid.cpp kld_sampling.cpp measurement_model.cpp pose_estimate.cpp
          shared_angle_estimator.cpp side_choice.cpp team_ball.cpp
  PUBLIC_LIBS Eigen3::Eigen naoloop_field naoloop_percepts)
