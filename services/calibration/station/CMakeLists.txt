# The station front end: sessions driven from the station, their storage, and the solver result as
# robot offsets (library naoloop_station, used by `naoloop calibrate`, `naoloop demo` and the
# solver service).
add_library(naoloop_station STATIC station_conversions.cpp session_store.cpp calibration_session.cpp)
target_compile_options(naoloop_station PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_station PUBLIC ${CMAKE_SOURCE_DIR}/services)
target_link_libraries(naoloop_station PUBLIC naoloop_dds naoloop_wire naoloop_offsets naoloop_calibration naoloop_config
                      naoloop_pose_planning naoloop_util naoloop_vision)

# What `naoloop calibrate` and `naoloop demo` show of a session (the result and wear tables, the
# report) and their backlash runs (session_output.h, backlash_runs.h).
add_library(naoloop_station_output STATIC session_output.cpp backlash_runs.cpp)
target_compile_options(naoloop_station_output PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop_station_output PUBLIC naoloop_station naoloop_rig naoloop_report naoloop_pose_planning
                      naoloop_calibration)
