# The real robot's interfaces: LoLA and the V4L2 cameras; their test doubles in fakes/.
add_subdirectory(lola)
add_subdirectory(v4l2)
add_subdirectory(fakes)
