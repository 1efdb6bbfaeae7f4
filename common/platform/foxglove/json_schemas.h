// The JSON schemas of the native channels' messages. Foxglove recognises its own types by the
// schema name; the schema lists the fields it shows in its message-path completion.
#pragma once

#include <string>

namespace naoloop::foxglove {

std::string raw_image_schema();              // foxglove.RawImage
std::string compressed_image_schema();       // foxglove.CompressedImage
std::string image_annotations_schema();      // foxglove.ImageAnnotations
std::string scene_update_schema();           // foxglove.SceneUpdate
std::string log_schema();                    // foxglove.Log
std::string calibration_progress_schema();   // naoloop.CalibrationProgress
std::string calibration_residuals_schema();  // naoloop.CalibrationResiduals

}  // namespace naoloop::foxglove
