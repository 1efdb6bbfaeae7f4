#include "localization/field_features/intersections.h"

#include <cmath>
#include <optional>

namespace naoloop::field_features {
namespace {

enum class Place { kOff, kEnd, kMiddle, kUnsure };

struct OnSegment {
  Place place = Place::kOff;
  Eigen::Vector2d arm = Eigen::Vector2d::UnitX();  // from P towards the segment's far end (kEnd)
};

OnSegment place_on(const GroundSegment& s, const Eigen::Vector2d& p, double tol, double middle_margin) {
  const double length = s.length_m();
  const double t = s.direction().dot(p - s.start_m);
  OnSegment o;
  if (t < -tol || t > length + tol) return o;
  if (t >= middle_margin && length - t >= middle_margin) {  // the line goes on both sides of P
    o.place = Place::kMiddle;
    return o;
  }
  const bool at_start = t < length / 2;
  o.place = (at_start ? s.start_open : s.end_open) ? Place::kUnsure : Place::kEnd;
  o.arm = at_start ? s.direction() : Eigen::Vector2d(-s.direction());
  return o;
}

std::optional<Eigen::Vector2d> line_crossing(const GroundSegment& a, const GroundSegment& b) {
  const Eigen::Vector2d da = a.direction(), db = b.direction();
  const double det = da.x() * (-db.y()) - da.y() * (-db.x());
  if (std::abs(det) < 1e-9) return std::nullopt;
  const Eigen::Vector2d r = b.start_m - a.start_m;
  const double t = (r.x() * (-db.y()) - r.y() * (-db.x())) / det;
  return a.start_m + t * da;
}

double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

// The field's lines meet at right angles: the corner of reference segment `r` (the bar of a T, the
// longer arm of an L) and the other, `o`, is where o's midpoint falls on r's line, and o's arm is
// r's normal on o's side.
struct SquaredCorner {
  Eigen::Vector2d position_m;
  Eigen::Vector2d other_arm;  // unit, from the corner towards o
};
SquaredCorner square(const GroundSegment& r, const GroundSegment& o) {
  const Eigen::Vector2d u = r.direction();
  const Eigen::Vector2d mid = 0.5 * (o.start_m + o.end_m);
  const Eigen::Vector2d p = r.start_m + u.dot(mid - r.start_m) * u;
  Eigen::Vector2d n(-u.y(), u.x());
  if (n.dot(mid - p) < 0.0) n = -n;
  return {p, n};
}

void circle_crossings(const FieldLines& lines, double radius_m, const IntersectionSettings& s,
                      std::vector<GroundIntersection>* out) {
  if (!lines.circle) return;
  const Eigen::Vector2d c = lines.circle->centre_m;
  for (const GroundSegment& seg : lines.segments) {
    const Eigen::Vector2d u = seg.direction();
    const Eigen::Vector2d n(-u.y(), u.x());
    if (std::abs(n.dot(c - seg.start_m)) > s.end_tolerance_m / 2) continue;
    for (const double side : {-1.0, 1.0}) {
      const Eigen::Vector2d x = c + side * radius_m * u;
      const double t = u.dot(x - seg.start_m);
      if (t < 0.0 || t > seg.length_m()) continue;
      out->push_back({field::FeatureType::kXCross, x, angle_of(u)});
    }
  }
}

}  // namespace

std::vector<GroundIntersection> find_intersections(const FieldLines& lines, double circle_radius_m,
                                                   const IntersectionSettings& s) {
  std::vector<GroundIntersection> out;
  const std::vector<GroundSegment>& segs = lines.segments;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    for (std::size_t j = i + 1; j < segs.size(); ++j) {
      if (std::abs(segs[i].direction().dot(segs[j].direction())) > s.max_cos) continue;
      const std::optional<Eigen::Vector2d> p = line_crossing(segs[i], segs[j]);
      if (!p) continue;
      const OnSegment a = place_on(segs[i], *p, s.end_tolerance_m, s.middle_margin_m);
      const OnSegment b = place_on(segs[j], *p, s.end_tolerance_m, s.middle_margin_m);
      if (a.place == Place::kEnd && b.place == Place::kEnd) {
        const bool a_longer = segs[i].length_m() >= segs[j].length_m();
        const SquaredCorner c = a_longer ? square(segs[i], segs[j]) : square(segs[j], segs[i]);
        const Eigen::Vector2d long_arm = a_longer ? a.arm : b.arm;
        out.push_back({field::FeatureType::kLCorner, c.position_m, angle_of(long_arm + c.other_arm)});
      } else if (a.place != b.place && (a.place == Place::kEnd || b.place == Place::kEnd) &&
                 (a.place == Place::kMiddle || b.place == Place::kMiddle)) {
        const bool a_stem = a.place == Place::kEnd;
        const SquaredCorner c = a_stem ? square(segs[j], segs[i]) : square(segs[i], segs[j]);
        out.push_back({field::FeatureType::kTJunction, c.position_m, angle_of(c.other_arm)});
      }
    }
  }
  circle_crossings(lines, circle_radius_m, s, &out);
  return out;
}

}  // namespace naoloop::field_features
