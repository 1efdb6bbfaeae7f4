# Field features in camera images: line points on scanlines, segments and the centre circle on the
# ground, L/T/X intersections, penalty marks, goal posts, the ball; percepts with their covariance.
naoloop_library(naoloop_field_features
  SOURCES colour_classes.cpp line_points.cpp line_fitting.cpp intersections.cpp blobs.cpp ball.cpp goal_posts.cpp
          field_feature_detector.cpp
  PUBLIC_LIBS naoloop_field naoloop_percepts Eigen3::Eigen ${OpenCV_LIBS})
