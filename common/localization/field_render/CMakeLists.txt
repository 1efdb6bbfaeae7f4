# Synthetic camera images of the field (lines, goals, ball, robots) through the shared camera sensor,
# with their ground truth.
naoloop_library(naoloop_field_render
  SOURCES ray_cast.cpp field_truth.cpp field_renderer.cpp
  PUBLIC_LIBS naoloop_field naoloop_percepts naoloop_vision naoloop_kinematics Eigen3::Eigen ${OpenCV_LIBS})
