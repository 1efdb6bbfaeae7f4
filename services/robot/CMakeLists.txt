# The process on the robot: sensing (joints, cameras, calibration poses).
add_subdirectory(sensing)
