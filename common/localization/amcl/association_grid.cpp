#include "localization/amcl/association_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace naoloop::amcl {
namespace {

constexpr double kBeyondCarpetM = 1.0;

Eigen::Vector2d circle_point(const field::FieldModel& field, const Eigen::Vector2d& p) {
  const double r = p.norm();
  if (r < 1e-9) return {field.centre_circle_radius_m(), 0.0};
  return p * (field.centre_circle_radius_m() / r);
}

}  // namespace

AssociationGrid::AssociationGrid(const field::FieldModel& field, double cell_m)
    : field_(field), cell_m_(cell_m) {
  if (!(cell_m > 0.0)) throw std::invalid_argument("association grid: cell_m must be positive");
  const field::FieldDimensions& d = field.dimensions();
  const double half_x = d.half_length_m() + d.border_strip_m + kBeyondCarpetM;
  const double half_y = d.half_width_m() + d.border_strip_m + kBeyondCarpetM;
  min_x_m_ = -half_x;
  min_y_m_ = -half_y;
  columns_ = static_cast<int>(std::ceil(2 * half_x / cell_m));
  rows_ = static_cast<int>(std::ceil(2 * half_y / cell_m));
  if (field.segments().size() >= 255) throw std::invalid_argument("association grid: too many segments");
  nearest_.assign(field::kFeatureTypeCount,
                  std::vector<std::uint8_t>(static_cast<std::size_t>(columns_ * rows_), 0));
  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < columns_; ++col) {
      const Eigen::Vector2d c(min_x_m_ + (col + 0.5) * cell_m, min_y_m_ + (row + 0.5) * cell_m);
      const std::size_t cell = static_cast<std::size_t>(row * columns_ + col);
      for (int t = 0; t < field::kFeatureTypeCount; ++t) {
        const auto type = static_cast<field::FeatureType>(t);
        double best = std::numeric_limits<double>::infinity();
        if (type == field::FeatureType::kLine) {
          const auto& segments = field.segments();
          for (std::size_t i = 0; i < segments.size(); ++i) {
            const double d2 = (segments[i].nearest_point(c) - c).squaredNorm();
            if (d2 < best) {
              best = d2;
              nearest_[t][cell] = static_cast<std::uint8_t>(i);
            }
          }
          if ((circle_point(field, c) - c).squaredNorm() < best) {
            nearest_[t][cell] = static_cast<std::uint8_t>(segments.size());
          }
        } else {
          const auto& points = field.points_of(type);
          for (std::size_t i = 0; i < points.size(); ++i) {
            const double d2 = (points[i].position_m - c).squaredNorm();
            if (d2 < best) {
              best = d2;
              nearest_[t][cell] = static_cast<std::uint8_t>(i);
            }
          }
        }
      }
    }
  }
}

int AssociationGrid::cell_of(const Eigen::Vector2d& p) const {
  const int col = std::clamp(static_cast<int>(std::floor((p.x() - min_x_m_) / cell_m_)), 0, columns_ - 1);
  const int row = std::clamp(static_cast<int>(std::floor((p.y() - min_y_m_) / cell_m_)), 0, rows_ - 1);
  return row * columns_ + col;
}

const field::FieldPoint& AssociationGrid::nearest_point(field::FeatureType type,
                                                        const Eigen::Vector2d& p) const {
  const int t = static_cast<int>(type);
  return field_.points_of(type)[nearest_[t][static_cast<std::size_t>(cell_of(p))]];
}

Eigen::Vector2d AssociationGrid::nearest_line_point(const Eigen::Vector2d& p) const {
  const std::uint8_t i =
      nearest_[static_cast<int>(field::FeatureType::kLine)][static_cast<std::size_t>(cell_of(p))];
  if (i == field_.segments().size()) return circle_point(field_, p);
  return field_.segments()[i].nearest_point(p);
}

}  // namespace naoloop::amcl
