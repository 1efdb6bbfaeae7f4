// Data association of percepts to field features in O(1): a grid over the carpet (field frame,
// field/README.md) that stores, per cell and per feature type, the feature nearest the cell's centre
// (for lines: the nearest segment, or the centre circle). A percept placed in the field by a
// particle is associated with its cell's feature: the nearest of its type in the field frame, up to
// the cell's size at the borders between two features' regions.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "localization/field/field_model.h"

namespace naoloop::amcl {

class AssociationGrid {
 public:
  // Cells of cell_m (> 0) over the carpet and 1 m beyond it (percepts of a wrong pose fall there).
  AssociationGrid(const field::FieldModel& field, double cell_m = 0.05);

  // The point feature of `type` (not kLine) nearest `p_field_m`.
  const field::FieldPoint& nearest_point(field::FeatureType type, const Eigen::Vector2d& p_field_m) const;
  // The point on a field line (a segment or the centre circle) nearest `p_field_m`.
  Eigen::Vector2d nearest_line_point(const Eigen::Vector2d& p_field_m) const;

 private:
  int cell_of(const Eigen::Vector2d& p_field_m) const;

  const field::FieldModel& field_;
  double cell_m_;
  double min_x_m_, min_y_m_;
  int columns_, rows_;
  // Per type (kFeatureTypeCount), per cell: an index into field_.points_of(type), or for kLine an
  // index into field_.segments() (segments().size(): the centre circle).
  std::vector<std::vector<std::uint8_t>> nearest_;
};

}  // namespace naoloop::amcl
