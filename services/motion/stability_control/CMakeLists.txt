# The stability control service; needs the walking engine and the balance controllers.
if(NOT TARGET naoloop_walk OR NOT TARGET naoloop_stability)
  message(STATUS "services/motion/stability_control: naoloop_walk / naoloop_stability not in the tree, not built")
  return()
endif()
add_library(naoloop_stability_app STATIC stability_app.cpp frame_assembler.cpp request_schedule.cpp service_config.cpp)
target_compile_options(naoloop_stability_app PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_stability_app PUBLIC ${CMAKE_SOURCE_DIR}/services)
target_link_libraries(naoloop_stability_app PUBLIC naoloop_dds naoloop_walk naoloop_stability naoloop_kinematics naoloop_config naoloop_util)

add_executable(naoloop-stability main.cpp)
target_compile_options(naoloop-stability PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop-stability PRIVATE naoloop_stability_app CLI11::CLI11)
