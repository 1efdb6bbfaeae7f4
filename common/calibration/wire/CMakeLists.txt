# Wire conversions: the generated IDL types <-> the domain types, one file per message family.
# No participants (common/platform/dds), no Ceres.
naoloop_library(naoloop_wire
  SOURCES calibration_codec.cpp camera_codec.cpp
  PUBLIC_LIBS naoloop_idl naoloop_offsets naoloop_calibration_data naoloop_robot ${OpenCV_LIBS}
  PRIVATE_LIBS naoloop_vision)
# The calibration samples of an MCAP recording as the solver converts them (`naoloop solve --from`).
naoloop_library(naoloop_recorded_samples
  SOURCES recorded_samples.cpp
  PUBLIC_LIBS naoloop_wire naoloop_calibration_data naoloop_recording naoloop_dds)
