# One robot's self-localization: AMCL fed odometry, percepts and the GameController's resets (no DDS).
naoloop_library(naoloop_self_locator
  SOURCES game_resets.cpp self_locator.cpp
  PUBLIC_LIBS Eigen3::Eigen naoloop_field naoloop_percepts naoloop_amcl)
