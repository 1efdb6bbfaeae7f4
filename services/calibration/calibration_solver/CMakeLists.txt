# The solver service (the station front end it uses is services/calibration/station).
add_executable(naoloop-calibration-solver main.cpp solver_app.cpp)
target_compile_options(naoloop-calibration-solver PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop-calibration-solver PRIVATE naoloop_station CLI11::CLI11)
