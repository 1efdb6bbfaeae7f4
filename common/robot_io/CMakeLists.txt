# The real robot's interfaces: LoLA and the V4L2 cameras.
add_subdirectory(lola)
add_subdirectory(v4l2)
