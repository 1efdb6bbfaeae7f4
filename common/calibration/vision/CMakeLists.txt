# Vision: OpenCV views of the camera and board models (common/calibration/camera), a renderer of synthetic camera
# images of the board, the board detector, the detect / render tools, and the one strict PNG / JPEG
# decoder (libjpeg and libpng directly) that every image read goes through.
naoloop_library(naoloop_vision
  SOURCES board.cpp camera_model.cpp yuv422.cpp sensor_model.cpp renderer.cpp view_sampler.cpp corner_refine.cpp detector.cpp
          image_decode.cpp image_file.cpp marker_tool.cpp
  PUBLIC_LIBS naoloop_camera ${OpenCV_LIBS}
  PRIVATE_LIBS naoloop_config naoloop_util naoloop_plot Eigen3::Eigen nlohmann_json::nlohmann_json JPEG::JPEG PNG::PNG)
