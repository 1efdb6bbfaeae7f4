# The motion system: the MuJoCo NAO, the walking engine, the balance controllers, the push experiments.
add_subdirectory(physics)
add_subdirectory(match_world)
add_subdirectory(walk)
add_subdirectory(preview_walk)
add_subdirectory(walk_engines)
add_subdirectory(stability)
add_subdirectory(stability_experiments)
