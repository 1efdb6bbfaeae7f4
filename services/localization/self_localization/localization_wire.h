// The localization's samples and the self-locator's types (common/localization/self_locator), both
// ways, each number checked on the way in.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "localization/ball_filter/ball_filter.h"
#include "localization/percepts/percept.h"
#include "localization/self_locator/self_locator.h"
#include "platform/dds/messages.h"

namespace naoloop::self_localization {

// A frame's landmarks as percepts (robot frame). The ball is no landmark and is left out. Empty, with
// `why` set, when a feature is not one: a coordinate or covariance not finite, a covariance that is
// not symmetric positive definite, a negative orientation deviation, a type out of range.
std::optional<std::vector<percepts::Percept>> percepts_from_wire(const msg::FieldFeatures& m,
                                                                 std::string* why);

// The frame's balls (robot frame, with their covariance). Empty, with `why` set, when a ball's
// position or covariance is not finite or its covariance not symmetric positive definite.
std::optional<std::vector<ball_filter::BallSighting>> balls_from_wire(const msg::FieldFeatures& m,
                                                                      std::string* why);

// The variances of the frame's shared angles; empty, with `why` set, when one is not a finite number
// >= 0.
std::optional<amcl::FrameAngleVariances> angle_variances_from_wire(const msg::FieldFeatures& m,
                                                                   std::string* why);

// This player's view of a GameController packet (player 1..5).
self_locator::GameView game_view_from_wire(const msg::GameControl& m, int player);

// The engine's pose since start (odometry frame); empty when a number is not finite.
std::optional<field::FieldPose> odometry_from_wire(const msg::Odometry& m);

msg::RobotPose robot_pose_to_wire(const std::string& robot_id, std::uint64_t stamp_ns,
                                  const self_locator::LocatorEstimate& e);

msg::BallEstimate ball_estimate_to_wire(const std::string& robot_id, std::uint64_t stamp_ns,
                                        const ball_filter::BallEstimate& e);

}  // namespace naoloop::self_localization
