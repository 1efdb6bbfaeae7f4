# The team process: coordination over the league's protocols.
add_subdirectory(team_coordination)
