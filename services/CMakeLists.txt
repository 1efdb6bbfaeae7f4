add_subdirectory(robot)        # naoloop-sensing
add_subdirectory(calibration)  # naoloop-marker-detection, the station, naoloop-calibration-solver
add_subdirectory(motion)       # naoloop-stability
add_subdirectory(team)         # naoloop-team
add_subdirectory(localization) # naoloop-field-features, naoloop-localization
add_subdirectory(behaviour)    # naoloop-behaviour
add_subdirectory(naoloop)      # the naoloop command line

# The main job (`naoloop demo`: a full calibration of a simulated robot over DDS) and the processes it
# starts. `deploy/setup.sh demo` builds only this; the test command builds everything.
add_custom_target(naoloop_main_job)
add_dependencies(naoloop_main_job naoloop naoloop-sensing naoloop-marker-detection naoloop-calibration-solver)
