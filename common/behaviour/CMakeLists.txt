# The behaviour system: from the robot's pose, the team's decision and the game state to a walk request.
add_subdirectory(core)
