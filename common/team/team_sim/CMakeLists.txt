# The team simulation: kinematic world, GameController script, lossy team channel, in-process team,
# synchronisation metrics, benchmark and pictures (no DDS).
naoloop_library(naoloop_team_sim
  SOURCES channel_model.cpp game_controller_feed.cpp game_script.cpp in_process_run.cpp lossy_channel.cpp
          claims_timeline.cpp sync_metrics.cpp team_benchmark.cpp team_plots.cpp team_world.cpp
          validity_metrics.cpp
  PUBLIC_LIBS naoloop_team naoloop_team_claims naoloop_team_robot naoloop_plot nlohmann_json::nlohmann_json ${OpenCV_LIBS})
# The team channel of `naoloop sim-team`: a relay over UDP on 127.0.0.1 with loss, delay and the
# message budget (team_relay.h; no DDS).
target_sources(naoloop_team_sim PRIVATE team_relay.cpp)
# The scripted GameController on 127.0.0.1 (`naoloop game-controller`; game_controller_sender.h).
target_sources(naoloop_team_sim PRIVATE game_controller_sender.cpp)
target_link_libraries(naoloop_team_sim PUBLIC naoloop_spl naoloop_util)
