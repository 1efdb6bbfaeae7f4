add_subdirectory(sensing)
add_subdirectory(naoloop)
