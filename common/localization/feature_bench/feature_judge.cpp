#include "localization/feature_bench/feature_judge.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace naoloop::feature_bench {
namespace {

struct Candidate {
  Eigen::Vector2d field_m;
  Eigen::Matrix2d covariance_field_m2;
  bool used = false;
};

Eigen::Matrix2d rotation(double theta_rad) {
  Eigen::Matrix2d r;
  r << std::cos(theta_rad), -std::sin(theta_rad), std::sin(theta_rad), std::cos(theta_rad);
  return r;
}

double nees_of(const Eigen::Vector2d& e, const Eigen::Matrix2d& cov) { return e.dot(cov.ldlt().solve(e)); }

// Matches the truths of one type against its candidates (module comment). `far` are the truths in
// sight beyond the judged range: a candidate left over near one of them is not judged.
void match(const std::vector<Eigen::Vector2d>& truths, const std::vector<Eigen::Vector2d>& far,
           std::vector<Candidate>* candidates, double radius_m, TypeFigures* f) {
  f->truths += static_cast<int>(truths.size());
  for (const Eigen::Vector2d& t : truths) {
    Candidate* best = nullptr;
    double best_d = radius_m;
    for (Candidate& c : *candidates) {
      const double d = (c.field_m - t).norm();
      if (!c.used && d <= best_d) best = &c, best_d = d;
    }
    if (best == nullptr) continue;
    best->used = true;
    ++f->detected;
    f->errors_m.push_back(best_d);
    f->nees.push_back(nees_of(best->field_m - t, best->covariance_field_m2));
  }
  for (const Candidate& c : *candidates) {
    const bool unjudged = !c.used && std::any_of(far.begin(), far.end(), [&](const Eigen::Vector2d& t) {
      return (c.field_m - t).norm() <= radius_m;
    });
    f->detections += !unjudged;
    f->false_positives += !c.used && !unjudged;
  }
}

}  // namespace

std::string judged_type_name(int index) {
  return index == kBallIndex ? "ball" : field::feature_name(static_cast<field::FeatureType>(index));
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto n = values.size();
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
  return values[std::min(n - 1, rank == 0 ? 0 : rank - 1)];
}

FeatureJudge::FeatureJudge(const field::FieldModel& field, const JudgeSettings& settings)
    : field_(field), settings_(settings) {}

void FeatureJudge::add_frame(const field_render::FieldTruth& truth,
                             const field_features::FeatureDetection& det, const field::FieldPose& pose,
                             JudgeFigures* figures) const {
  ++figures->frames;
  const Eigen::Matrix2d r = rotation(pose.theta_rad);
  for (int type = 1; type < field::kFeatureTypeCount; ++type) {
    std::vector<Eigen::Vector2d> truths, far;
    for (const field_render::TrueFeature& t : truth.points) {
      if (static_cast<int>(t.type) != type) continue;
      const bool judged = (t.field_m - pose.position_m()).norm() <= settings_.max_point_range_m;
      (judged ? truths : far).push_back(t.field_m);
    }
    std::vector<Candidate> candidates;
    for (const field_features::DetectedFeature& d : det.features) {
      if (static_cast<int>(d.percept.type) != type) continue;
      candidates.push_back(
          {pose.to_field(d.percept.position_m), r * d.percept.covariance_m2 * r.transpose()});
    }
    match(truths, far, &candidates, settings_.match_radius_m,
          &figures->types[static_cast<std::size_t>(type)]);
  }
  std::vector<Eigen::Vector2d> balls, far_balls;
  if (truth.ball) {
    const bool judged = (truth.ball->field_m - pose.position_m()).norm() <= settings_.max_point_range_m;
    (judged ? balls : far_balls).push_back(truth.ball->field_m);
  }
  std::vector<Candidate> ball_candidates;
  for (const field_features::BallPercept& b : det.balls) {
    ball_candidates.push_back({pose.to_field(b.position_m), r * b.covariance_m2 * r.transpose()});
  }
  match(balls, far_balls, &ball_candidates, settings_.match_radius_m, &figures->types[kBallIndex]);
  judge_lines(truth, det, pose, &figures->types[static_cast<std::size_t>(field::FeatureType::kLine)]);
}

void FeatureJudge::judge_lines(const field_render::FieldTruth& truth,
                               const field_features::FeatureDetection& det, const field::FieldPose& pose,
                               TypeFigures* f) const {
  const Eigen::Matrix2d r = rotation(pose.theta_rad);
  std::vector<Eigen::Vector2d> found;
  for (const field_features::DetectedFeature& d : det.features) {
    if (d.percept.type != field::FeatureType::kLine) continue;
    const Eigen::Vector2d p = pose.to_field(d.percept.position_m);
    ++f->detections;
    const Eigen::Vector2d nearest = field_.nearest_line_point(p);
    const double e = (nearest - p).norm();
    if (e > settings_.line_tolerance_m) {
      ++f->false_positives;
      continue;
    }
    found.push_back(p);
    f->errors_m.push_back(e);
    // Only the error across the line is known: its NEES has one degree of freedom, so twice it.
    if (e > 1e-12) {
      const Eigen::Vector2d n = (nearest - p) / e;
      const Eigen::Matrix2d cov = r * d.percept.covariance_m2 * r.transpose();
      f->nees.push_back(2.0 * e * e / n.dot(cov * n));
    }
  }
  for (const field_render::TrueFeature& t : truth.line_points) {
    if ((t.field_m - pose.position_m()).norm() > settings_.max_line_range_m) continue;
    ++f->truths;
    const bool covered = std::any_of(found.begin(), found.end(), [&](const Eigen::Vector2d& p) {
      return (p - t.field_m).norm() <= settings_.line_coverage_m;
    });
    f->detected += covered;
  }
}

}  // namespace naoloop::feature_bench
