# The motion process: stability control.
add_subdirectory(stability_control)
