# Vision: the marker board, a renderer of synthetic camera images of it, and the board detector.
naoloop_library(naoloop_vision
  SOURCES board.cpp camera_model.cpp yuv422.cpp renderer.cpp view_sampler.cpp corner_refine.cpp detector.cpp
          marker_tool.cpp
  PUBLIC_LIBS ${OpenCV_LIBS}
  PRIVATE_LIBS naoloop_util yaml-cpp Eigen3::Eigen nlohmann_json::nlohmann_json)
