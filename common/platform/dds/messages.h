// The generated wire types and the typed writer and reader of each (one per entry of wire_types.h).
#pragma once

#include "calibration.h"
#include "calibrationPubSubTypes.h"
#include "camera.h"
#include "cameraPubSubTypes.h"
#include "localization.h"
#include "localizationPubSubTypes.h"
#include "marker.h"
#include "markerPubSubTypes.h"
#include "motion.h"
#include "motionPubSubTypes.h"
#include "platform/dds/typed_reader.h"
#include "platform/dds/typed_writer.h"
#include "platform/dds/wire_types.h"
#include "robot_state.h"
#include "robot_statePubSubTypes.h"
#include "team.h"
#include "teamPubSubTypes.h"

namespace naoloop::dds {

#define NAOLOOP_DDS_ALIASES(Type)                                     \
  using Type##Writer = TypedWriter<msg::Type, msg::Type##PubSubType>; \
  using Type##Reader = TypedReader<msg::Type, msg::Type##PubSubType>;

NAOLOOP_WIRE_TYPES(NAOLOOP_DDS_ALIASES)

#undef NAOLOOP_DDS_ALIASES

}  // namespace naoloop::dds
