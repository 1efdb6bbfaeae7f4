# The ball on the field from one robot's sightings (Eigen only, no DDS).
naoloop_library(naoloop_ball_filter
  SOURCES ball_filter.cpp
  PUBLIC_LIBS Eigen3::Eigen naoloop_field)
