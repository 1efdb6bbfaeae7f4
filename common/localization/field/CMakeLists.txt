# The field model of the localization: lines, intersections, circle, marks, posts, from config/field/.
naoloop_library(naoloop_field
  SOURCES field_dimensions.cpp field_model.cpp
  PUBLIC_LIBS Eigen3::Eigen naoloop_util
  PRIVATE_LIBS naoloop_config)
