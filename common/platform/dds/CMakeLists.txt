# DDS plumbing: profiles, RAII participant / typed writer / typed reader, topic catalogue, JSON views.
naoloop_library(naoloop_dds
  SOURCES dds_options.cpp participant.cpp participant_id.cpp json_codec.cpp team_json.cpp discovery_monitor.cpp dds_security.cpp
  PUBLIC_LIBS naoloop_security naoloop_config naoloop_idl naoloop_robot naoloop_offsets naoloop_util fastrtps fastcdr nlohmann_json::nlohmann_json)
# Paths to numeric fields of the messages' JSON views (field_path.h; `naoloop bag plot`).
target_sources(naoloop_dds PRIVATE field_path.cpp)
# `naoloop bench-dds`: the project's DDS path against raw Fast DDS (dds_bench.h).
naoloop_library(naoloop_dds_bench SOURCES dds_bench.cpp PUBLIC_LIBS naoloop_dds PRIVATE_LIBS naoloop_util)
