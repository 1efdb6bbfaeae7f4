#include "robot/sensing/field_camera.h"

namespace naoloop::sensing {
namespace {

// One ray per pixel: a robot's camera stream renders at its frame rate on a shared core.
constexpr int kSamplesPerAxis = 1;

}  // namespace

FieldCamera::FieldCamera(const field::FieldModel& field, const std::string& camera, int width_px,
                         int height_px, ImageEncoding encoding, field_render::FieldScene scene)
    : scene_(std::move(scene)), encoding_(encoding) {
  const auto intrinsics =
      camera::load_camera(camera::default_camera_path(), camera).scaled_to(width_px, height_px);
  renderer_ = std::make_unique<field_render::FieldRenderer>(field, intrinsics, kSamplesPerAxis);
  settings_.samples_per_axis = kSamplesPerAxis;
  // Chroma is shared by pixel pairs once: by the YUYV encoding, or by the sensor otherwise.
  if (encoding_ == ImageEncoding::kYuv422) settings_.yuv422 = false;
}

EncodedImage FieldCamera::render(const kinematics::Transformd& field_from_optical, std::uint64_t seed) const {
  return encode_image(renderer_->render(field_from_optical, scene_, settings_, seed).bgr, encoding_, 90);
}

}  // namespace naoloop::sensing
