# The team system: posts and roles, the league's protocols, the claims protocol, the team simulation.
add_subdirectory(core)
add_subdirectory(spl)
add_subdirectory(claims)
add_subdirectory(team_robot)
add_subdirectory(team_sim)
