# The simulated match's DDS side (README.md): the match world's cameras on DDS.
add_library(naoloop_match_sim STATIC world_image_publisher.cpp)
target_compile_options(naoloop_match_sim PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_match_sim PUBLIC ${CMAKE_SOURCE_DIR}/services)
target_link_libraries(naoloop_match_sim PUBLIC naoloop_match_world_cameras naoloop_match_world naoloop_dds naoloop_util)
