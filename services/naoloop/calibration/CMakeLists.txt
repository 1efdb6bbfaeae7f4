# The calibration system's commands: the main job (demo), the station front end (calibrate), the
# solver and planner tools (solve, plan-poses, observe, bench-accuracy), marker vision (detect,
# render, sim-render) and the team's offsets (offsets).
naoloop_command_library(naoloop_calibration_commands
  SOURCES calibration_commands.cpp cmd_bench_accuracy.cpp cmd_calibrate.cpp cmd_demo.cpp demo_truth.cpp cmd_detect.cpp
          cmd_observe.cpp cmd_offsets.cpp cmd_plan_poses.cpp cmd_sim_render.cpp cmd_solve.cpp
  LIBS naoloop_station_output naoloop_station naoloop_recorded_samples naoloop_calibration naoloop_pose_planning
       naoloop_vision naoloop_camera naoloop_rig naoloop_report naoloop_offsets naoloop_wire naoloop_dds
       naoloop_security naoloop_launch)
