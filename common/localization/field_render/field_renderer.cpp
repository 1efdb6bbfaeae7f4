#include "localization/field_render/field_renderer.h"

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "calibration/vision/yuv422.h"

namespace naoloop::field_render {
namespace {

// The light on white objects: from above and a little ahead, an ambient share so shadows stay grey.
const Eigen::Vector3d kLightDirection = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();
constexpr float kAmbient = 0.55f;

std::array<cv::Vec3f, kMaterialCount> material_colours(const SceneColours& c, double gamma,
                                                       double saturation) {
  const auto lin = [&](const Rgb& rgb) {
    return vision::desaturate(vision::to_linear_bgr(rgb, gamma), saturation);
  };
  std::array<cv::Vec3f, kMaterialCount> out;
  out[static_cast<int>(Material::kBackground)] = lin(c.background);
  out[static_cast<int>(Material::kFloor)] = lin(c.floor);
  out[static_cast<int>(Material::kCarpet)] = lin(c.carpet);
  out[static_cast<int>(Material::kLine)] = lin(c.line);
  out[static_cast<int>(Material::kGoal)] = lin(c.goal);
  out[static_cast<int>(Material::kBallWhite)] = lin(c.ball_white);
  out[static_cast<int>(Material::kBallBlack)] = lin(c.ball_black);
  out[static_cast<int>(Material::kRobot)] = lin(c.robot);
  return out;
}

bool is_object(Material m) {
  return m == Material::kGoal || m == Material::kBallWhite || m == Material::kBallBlack ||
         m == Material::kRobot;
}

}  // namespace

void FieldRenderSettings::validate() const {
  SensorSettings::validate();
  if (samples_per_axis < 1 || samples_per_axis > 4) {
    throw std::invalid_argument("render setting 'samples_per_axis' must be in 1..4");
  }
  if (!(truth.margin_px >= 0.0 && truth.line_step_m > 0.005 && truth.min_circle_fraction >= 0.0 &&
        truth.min_circle_fraction <= 1.0)) {
    throw std::invalid_argument("render setting 'truth' out of range");
  }
}

kinematics::Transformd field_from_robot(const field::FieldPose& pose) {
  kinematics::Transformd t = kinematics::Transformd::FromRotation(kinematics::rotation_z(pose.theta_rad));
  t.translation = Eigen::Vector3d(pose.x_m, pose.y_m, 0.0);
  return t;
}

cv::Mat FieldFrame::yuyv() const { return vision::bgr_to_yuyv(bgr); }

FieldRenderer::FieldRenderer(const field::FieldModel& field, camera::CameraIntrinsics camera,
                             int samples_per_axis)
    : field_(field), camera_(std::move(camera)), samples_(samples_per_axis) {
  camera_.validate();
  if (samples_ < 1 || samples_ > 4)
    throw std::invalid_argument("field renderer: samples_per_axis must be in 1..4");
  const int n = samples_;
  sample_rays_.create(camera_.height_px * n, camera_.width_px * n, CV_32FC2);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int j = 0; j < sample_rays_.rows; ++j) {
    auto* row = sample_rays_.ptr<cv::Vec2f>(j);
    for (int i = 0; i < sample_rays_.cols; ++i) {
      // Sample (i, j) sits at the centre of its sub-square of pixel (i / n, j / n).
      const Eigen::Vector2d uv((i + 0.5) / n - 0.5, (j + 0.5) / n - 0.5);
      const std::optional<Eigen::Vector2d> xy = camera_.try_undistort(uv);
      row[i] = xy ? cv::Vec2f(static_cast<float>(xy->x()), static_cast<float>(xy->y())) : cv::Vec2f(nan, nan);
    }
  }
}

cv::Mat FieldRenderer::linear_scene(const kinematics::Transformd& field_from_optical,
                                    const SceneGeometry& geometry, const FieldRenderSettings& settings,
                                    double saturation) const {
  const std::array<cv::Vec3f, kMaterialCount> colour =
      material_colours(settings.colours, settings.gamma, saturation);
  const int n = samples_, w = camera_.width_px, h = camera_.height_px;
  const float weight = 1.0f / static_cast<float>(n * n);
  const Eigen::Matrix3d& r = field_from_optical.rotation;
  const Eigen::Vector3d& origin = field_from_optical.translation;
  cv::Mat linear(h, w, CV_32FC3, cv::Scalar::all(0));
  for (int j = 0; j < h * n; ++j) {
    const auto* ray = sample_rays_.ptr<cv::Vec2f>(j);
    auto* out = linear.ptr<cv::Vec3f>(j / n);
    for (int i = 0; i < w * n; ++i) {
      cv::Vec3f c = colour[static_cast<int>(Material::kBackground)];
      if (!std::isnan(ray[i][0])) {
        const Eigen::Vector3d d = r * Eigen::Vector3d(ray[i][0], ray[i][1], 1.0);
        const RayHit hit = geometry.cast(origin, d);
        c = colour[static_cast<int>(hit.material)];
        if (is_object(hit.material)) {
          c *= kAmbient +
               (1.0f - kAmbient) * static_cast<float>(std::max(0.0, hit.normal.dot(kLightDirection)));
        }
      }
      out[i / n] += weight * c;
    }
  }
  return linear;
}

FieldFrame FieldRenderer::render(const kinematics::Transformd& field_from_optical, const FieldScene& scene,
                                 const FieldRenderSettings& settings, std::uint64_t seed) const {
  settings.validate();
  if (settings.samples_per_axis != samples_) {
    throw std::invalid_argument("field renderer: the settings' samples_per_axis is not the renderer's");
  }
  if (!(field_from_optical.translation.z() > 1e-6)) {
    throw std::invalid_argument("field renderer: the camera must be above the ground (z > 0)");
  }
  std::mt19937_64 rng(seed);
  FieldFrame frame;
  frame.sensor = vision::draw_sensor(rng, settings, camera_.width_px);
  const SceneGeometry geometry(field_, scene);
  cv::Mat linear = linear_scene(field_from_optical, geometry, settings, frame.sensor.saturation);
  frame.bgr = vision::sensor_image(linear, settings, frame.sensor, seed);
  frame.truth = field_truth(field_, geometry, scene, camera_, field_from_optical, settings.truth);
  return frame;
}

}  // namespace naoloop::field_render
