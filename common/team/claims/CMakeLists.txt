# The claims protocol: the Leader as a claim, the posts as an authority's epoch, membership and the
# keeper from the GameController, its 42-byte team message and its send policy (no DDS).
naoloop_library(naoloop_team_claims
  SOURCES claims_message.cpp claims_robot.cpp claims_send_policy.cpp claims_table.cpp
          game_controller_view.cpp leader_claim.cpp posts_epoch.cpp
  PUBLIC_LIBS naoloop_team naoloop_spl)
