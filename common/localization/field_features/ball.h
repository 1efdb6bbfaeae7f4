// The ball in the colour classes (colour_classes.h), robot frame. Its black patches are the only dark
// pixels on a field, so the search starts there and does not need the ball apart from the lines it
// lies on:
//   each dark region below the horizon row seeds a ball centre; three times the centre moves to the
//   mean of the ball-coloured (white or dark) pixels within the ball's image radius about it (the
//   centre's ray meets the plane z = r at the ball centre B; the radius is fx r / |B - C|), then
//   twice to the middle of the non-green extent of its row and column (within 1.4 radii);
//   a ball when, in that disc, non-green pixels cover at least ball_min_cover, dark ones
//   ball_min_dark_share and white ones ball_min_white_share, and green covers ball_min_ring_green
//   of the ring from 1.2 to 1.7 radii around it (lines may cross the ring). One ball per disc.
#pragma once

#include <vector>

#include "localization/field_features/blobs.h"

namespace naoloop::field_features {

std::vector<GroundBlob> find_balls(const ColourImage& colours, const percepts::GroundCamera& camera,
                                   int first_row, const BlobSettings& settings);

}  // namespace naoloop::field_features
