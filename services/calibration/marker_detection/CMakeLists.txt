add_library(naoloop_marker_detection_app STATIC marker_detection_app.cpp)
target_compile_options(naoloop_marker_detection_app PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_marker_detection_app PUBLIC ${CMAKE_SOURCE_DIR}/services)
target_link_libraries(naoloop_marker_detection_app PUBLIC naoloop_dds naoloop_wire naoloop_vision naoloop_util)

add_executable(naoloop-marker-detection main.cpp)
target_compile_options(naoloop-marker-detection PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop-marker-detection PRIVATE naoloop_marker_detection_app CLI11::CLI11)
