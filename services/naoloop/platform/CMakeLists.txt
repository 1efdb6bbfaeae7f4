# The platform's commands: recordings (bag, record, replay), DDS tools (echo, topics, bench-dds),
# the live view (view), DDS Security (security) and kinematics (fk).
naoloop_command_library(naoloop_platform_commands
  SOURCES platform_commands.cpp cmd_bag.cpp bag_plot.cpp cmd_bench_dds.cpp cmd_echo.cpp cmd_fk.cpp
          cmd_record.cpp cmd_replay.cpp cmd_security.cpp cmd_topics.cpp cmd_view.cpp
  LIBS naoloop_dds naoloop_dds_raw naoloop_dds_bench naoloop_recording naoloop_security naoloop_kinematics
       naoloop_launch naoloop_plot naoloop_live_view ${OpenCV_LIBS})
target_include_directories(naoloop_platform_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
