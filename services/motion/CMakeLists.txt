# The motion process: stability control; the simulated match's DDS side.
add_subdirectory(stability_control)
add_subdirectory(match_sim)  # the simulated match: the world's cameras on DDS, naoloop sim-match's run
