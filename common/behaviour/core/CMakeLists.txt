# The behaviour: go to the post, play the ball, keep the goal, the Palang kick-off (no DDS).
naoloop_library(naoloop_behaviour
  SOURCES behaviour.cpp ball_play.cpp keeper.cpp walk_to_pose.cpp
  PUBLIC_LIBS naoloop_team)
