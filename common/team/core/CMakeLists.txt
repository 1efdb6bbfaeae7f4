# Task assignment of the team (formation, travel costs, roles, min-max matching, auction; no DDS).
naoloop_library(naoloop_team
  SOURCES assignment.cpp auction.cpp field_geometry.cpp formation.cpp min_max_assignment.cpp roles.cpp
          task_assigner.cpp task_list.cpp team_snapshot.cpp travel_cost.cpp
  PRIVATE_LIBS naoloop_config naoloop_util)
