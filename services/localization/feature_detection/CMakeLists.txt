add_library(naoloop_feature_detection_app STATIC believed_camera.cpp features_message.cpp feature_detection_app.cpp)
target_compile_options(naoloop_feature_detection_app PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_feature_detection_app PUBLIC ${CMAKE_SOURCE_DIR}/services)
target_link_libraries(naoloop_feature_detection_app PUBLIC naoloop_dds naoloop_wire naoloop_field_features
                      naoloop_percepts naoloop_offsets naoloop_kinematics naoloop_util)

add_executable(naoloop-field-features main.cpp)
target_compile_options(naoloop-field-features PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop-field-features PRIVATE naoloop_feature_detection_app CLI11::CLI11)
