# DDS samples to Foxglove-native messages (JSON with Foxglove's schemas): used by naoloop view and
# naoloop record --foxglove.
naoloop_library(naoloop_foxglove
  SOURCES base64.cpp channel_names.cpp json_schemas.cpp image_messages.cpp field_scene.cpp calibration_messages.cpp
          native_converter.cpp native_recording.cpp
  PUBLIC_LIBS naoloop_dds naoloop_recording naoloop_idl nlohmann_json::nlohmann_json)
