// Goal posts in the colour classes (blobs.h states the method), robot frame.
#pragma once

#include <vector>

#include "localization/field_features/blobs.h"

namespace naoloop::field_features {

std::vector<GroundBlob> find_posts(const ColourImage& colours, const percepts::GroundCamera& camera,
                                   const BlobSettings& settings);

}  // namespace naoloop::field_features
