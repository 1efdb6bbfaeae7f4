# The Foxglove WebSocket protocol, server side (Boost.Beast): no DDS here; naoloop view feeds it
# (common/platform/dds/live_view.cpp, built below as naoloop_live_view: it needs both sides).
find_package(Threads REQUIRED)
naoloop_library(naoloop_foxglove_ws
  SOURCES protocol.cpp client_queue.cpp session.cpp server.cpp
  PUBLIC_LIBS Boost::headers nlohmann_json::nlohmann_json Threads::Threads)

# naoloop view's DDS side: the project's topics as raw CDR into the server, and their native
# channels (common/platform/foxglove).
naoloop_library(naoloop_live_view
  SOURCES ${CMAKE_SOURCE_DIR}/common/platform/dds/live_view.cpp ${CMAKE_SOURCE_DIR}/common/platform/dds/topic_glob.cpp
  PUBLIC_LIBS naoloop_foxglove_ws naoloop_foxglove naoloop_dds_raw)
