# The behaviour process: pose, team decision and game to walk requests.
add_subdirectory(behaviour_control)  # naoloop-behaviour
