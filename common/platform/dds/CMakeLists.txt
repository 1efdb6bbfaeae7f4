# DDS plumbing: profiles, RAII participant / typed writer / typed reader, topic catalogue, JSON views.
naoloop_library(naoloop_dds
  SOURCES dds_options.cpp participant.cpp json_codec.cpp team_json.cpp discovery_monitor.cpp dds_security.cpp
  PUBLIC_LIBS naoloop_security naoloop_config naoloop_idl naoloop_robot naoloop_offsets naoloop_util fastrtps fastcdr nlohmann_json::nlohmann_json)
