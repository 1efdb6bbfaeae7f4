#LoLA : the frames against hand - written MessagePack bytes, the joint order map, malformed frames,
#the socket framing(common / lola, no DDS).
naoloop_test(lola_tests SOURCES lola_codec_test.cpp lola_joint_order_test.cpp lola_frame_stream_test.cpp LIBS
                 naoloop_lola LABELS unit lola)

# A calibration session end to end through the fake LoLA (naoloop demo --robot-io lola), and the
# sensing service's safety path seen in the answers the fake recorded.
naoloop_test(lola_integration_tests
  SOURCES lola_integration_test.cpp
  LIBS naoloop_lola naoloop_util nlohmann_json::nlohmann_json
  LABELS integration dds lola)
add_dependencies(lola_integration_tests naoloop naoloop-sensing naoloop-marker-detection naoloop-calibration-solver)
