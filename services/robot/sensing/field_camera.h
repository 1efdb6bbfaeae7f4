// A simulated NAO camera on the SPL field: what it sees from its true optical frame in the field
// frame (common/localization/field_render), encoded as the stream asks (sim_camera.h).
#pragma once

#include <memory>
#include <string>

#include "localization/field/field_model.h"
#include "localization/field_render/field_renderer.h"
#include "robot/sensing/sim_camera.h"

namespace naoloop::sensing {

class FieldCamera final : public CameraRenderer {
 public:
  // `camera` is "top" or "bottom" of config/cameras; images at width x height; `field` outlives it.
  // The scene (ball, other robots) is drawn as given.
  FieldCamera(const field::FieldModel& field, const std::string& camera, int width_px, int height_px,
              ImageEncoding encoding, field_render::FieldScene scene);

  // The image seen from `field_from_optical` (T_field_optical).
  EncodedImage render(const kinematics::Transformd& field_from_optical, std::uint64_t seed) const override;

 private:
  std::unique_ptr<field_render::FieldRenderer> renderer_;
  field_render::FieldRenderSettings settings_;
  field_render::FieldScene scene_;
  ImageEncoding encoding_;
};

}  // namespace naoloop::sensing
