# The NAO V6's LoLA interface without DDS: the MessagePack frames both ways, the joint order map and
# the Unix stream socket that carries them.
find_package(msgpack-cxx CONFIG QUIET)
if(TARGET msgpack-cxx)
  set(NAOLOOP_MSGPACK msgpack-cxx)
else()
  find_package(msgpackc-cxx CONFIG REQUIRED NAMES msgpackc-cxx msgpack)
  set(NAOLOOP_MSGPACK msgpackc-cxx)
endif()
naoloop_library(naoloop_lola SOURCES joint_order.cpp sensor_codec.cpp actuator_codec.cpp msgpack_fields.cpp
  frame_stream.cpp
  PUBLIC_LIBS naoloop_robot PRIVATE_LIBS ${NAOLOOP_MSGPACK})
