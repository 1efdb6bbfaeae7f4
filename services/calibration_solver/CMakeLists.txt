# The station side: session storage, wire <-> calibration conversions (library naoloop_station, also
# used by `naoloop calibrate` and `naoloop demo`) and the solver service.
add_library(naoloop_station STATIC station_conversions.cpp session_store.cpp calibration_session.cpp)
target_compile_options(naoloop_station PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_station PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(naoloop_station PUBLIC naoloop_dds naoloop_offsets naoloop_calibration naoloop_planning naoloop_util
                      naoloop_marker_detection_app)  # decode_image: a sample's camera image to BGR

add_executable(naoloop-calibration-solver main.cpp solver_app.cpp)
target_compile_options(naoloop-calibration-solver PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop-calibration-solver PRIVATE naoloop_station CLI11::CLI11)
