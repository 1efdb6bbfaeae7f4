# The motion system's commands: the motion loop over DDS (demo-walk, bench-loop and its raw-echo,
# push), the in-process physics tools (physics-model, bench-stability, tune-balance) and the match
# world behind its LoLA sockets (sim-world).
naoloop_command_library(naoloop_motion_commands
  SOURCES motion_commands.cpp cmd_bench_loop.cpp cmd_bench_stability.cpp cmd_bench_walk.cpp cmd_demo_walk.cpp cmd_physics_model.cpp
          cmd_push.cpp cmd_sim_match.cpp cmd_sim_world.cpp cmd_tune_balance.cpp
  LIBS naoloop_motion_loop naoloop_physics naoloop_match_world_lola naoloop_match_world_cameras naoloop_match_sim naoloop_match_run naoloop_plot naoloop_walk naoloop_walk_engines naoloop_stability naoloop_stability_experiments
       naoloop_dds naoloop_launch naoloop_platform_commands)
