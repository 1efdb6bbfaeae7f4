// The generated wire types and the typed writers/readers for each topic.
#pragma once

#include "calibration.h"
#include "calibrationPubSubTypes.h"
#include "camera.h"
#include "cameraPubSubTypes.h"
#include "marker.h"
#include "markerPubSubTypes.h"
#include "motion.h"
#include "motionPubSubTypes.h"
#include "platform/dds/typed_reader.h"
#include "platform/dds/typed_writer.h"
#include "robot_state.h"
#include "robot_statePubSubTypes.h"
#include "team.h"
#include "teamPubSubTypes.h"

namespace naoloop::dds {

#define NAOLOOP_DDS_ALIASES(Type)                                     \
  using Type##Writer = TypedWriter<msg::Type, msg::Type##PubSubType>; \
  using Type##Reader = TypedReader<msg::Type, msg::Type##PubSubType>;

NAOLOOP_DDS_ALIASES(JointState)
NAOLOOP_DDS_ALIASES(InertialState)
NAOLOOP_DDS_ALIASES(CameraImage)
NAOLOOP_DDS_ALIASES(MarkerDetection)
NAOLOOP_DDS_ALIASES(CalibrationCommand)
NAOLOOP_DDS_ALIASES(CalibrationSample)
NAOLOOP_DDS_ALIASES(CalibrationStatus)
NAOLOOP_DDS_ALIASES(CalibrationOffsets)
NAOLOOP_DDS_ALIASES(JointCommand)
NAOLOOP_DDS_ALIASES(FootPressure)
NAOLOOP_DDS_ALIASES(WalkRequest)
NAOLOOP_DDS_ALIASES(StabilityState)
NAOLOOP_DDS_ALIASES(TeamState)
NAOLOOP_DDS_ALIASES(TeamDecision)
NAOLOOP_DDS_ALIASES(TeamPerception)
NAOLOOP_DDS_ALIASES(GameControl)
NAOLOOP_DDS_ALIASES(PushCommand)

#undef NAOLOOP_DDS_ALIASES

}  // namespace naoloop::dds
