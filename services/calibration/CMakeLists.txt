# The calibration processes: marker detection, the station session (a library the naoloop command line runs), the solver service.
add_subdirectory(marker_detection)
add_subdirectory(station)
add_subdirectory(calibration_solver)
