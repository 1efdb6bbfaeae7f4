# The league's protocols (no DDS): GameController data and return data, the team message codec,
# the message budget, the send policy, the teammate table, UDP sockets, drop counters.
naoloop_library(naoloop_spl
  SOURCES drop_reason.cpp game_control_data.cpp return_data.cpp team_message.cpp message_budget.cpp
          send_policy.cpp teammate_table.cpp udp_socket.cpp endpoint.cpp
  PUBLIC_LIBS naoloop_team naoloop_util)
