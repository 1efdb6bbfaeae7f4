#LoLA : the frames against hand - written MessagePack bytes, the joint order map, malformed frames,
#the socket framing(common / lola, no DDS).
naoloop_test(lola_tests SOURCES lola_codec_test.cpp lola_joint_order_test.cpp lola_frame_stream_test.cpp LIBS
                 naoloop_lola LABELS unit lola)
