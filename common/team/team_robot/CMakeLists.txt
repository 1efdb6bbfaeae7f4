# One robot's team coordination, whatever carries its packets (no DDS, no simulation): the DDS
# service and the in-process team simulation run it.
naoloop_library(naoloop_team_robot
  SOURCES team_robot.cpp assigner_robot.cpp claims_team_robot.cpp
  PUBLIC_LIBS naoloop_team naoloop_spl naoloop_team_claims)
