# The team system's commands: sim-team and bench-team (naoloop-team processes in the team simulation),
# game-controller (a scripted GameController on 127.0.0.1).
naoloop_command_library(naoloop_team_commands
  SOURCES team_commands.cpp cmd_bench_team.cpp cmd_game_controller.cpp cmd_sim_team.cpp
  LIBS naoloop_sim_team_run naoloop_team_sim naoloop_dds)
