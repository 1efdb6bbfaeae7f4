// Benchmark of the marker detector against OpenCV's findChessboardCornersSB on rendered frames.
//
// For each scenario and resolution it renders N seeded calibration views (view_sampler.h) and runs
// both detectors on the same frames: ours on the BGR image, findChessboardCornersSB on its
// grayscale (NORMALIZE_IMAGE; --sb-accuracy adds ACCURACY, --sb-exhaustive EXHAUSTIVE: both slow it
// down several times). Errors are measured against the renderer's
// true corners: ours by corner id, OpenCV's by nearest true corner (it does not know the ids). A
// frame counts as "wrong" when a reported corner is more than 1 px from its truth. Times are per
// frame on one thread (cv::setNumThreads(1)), wall clock and thread CPU time.
//
//   vision_bench [--frames N] [--seed S] [--json] [--scenario realistic|low_contrast|all]
//                [--sb-accuracy] [--sb-exhaustive]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "calibration/vision/board.h"
#include "calibration/vision/camera_model.h"
#include "calibration/vision/detector.h"
#include "calibration/vision/renderer.h"
#include "calibration/vision/view_sampler.h"

namespace nv = naoloop::vision;

namespace {

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double wall_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

struct Stats {
  int frames = 0, found = 0, wrong = 0;
  std::vector<double> errors;  // per corner, px, found and not wrong frames only
  double wall_ms = 0.0, cpu_ms = 0.0;

  double rate() const { return frames > 0 ? 100.0 * found / frames : 0.0; }
  double rms() const {
    double s = 0.0;
    for (double e : errors) s += e * e;
    return errors.empty() ? NAN : std::sqrt(s / static_cast<double>(errors.size()));
  }
  double percentile(double p) const {
    if (errors.empty()) return NAN;
    std::vector<double> e = errors;
    const auto k = static_cast<std::size_t>(
        std::min<double>(static_cast<double>(e.size() - 1), p * static_cast<double>(e.size())));
    std::nth_element(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(k), e.end());
    return e[k];
  }
  double max() const { return errors.empty() ? NAN : *std::max_element(errors.begin(), errors.end()); }
  nlohmann::json to_json() const {
    return {{"frames", frames},
            {"found", found},
            {"wrong", wrong},
            {"detection_rate_pct", rate()},
            {"rms_px", rms()},
            {"p95_px", percentile(0.95)},
            {"max_px", max()},
            {"wall_ms_per_frame", frames ? wall_ms / frames : NAN},
            {"cpu_ms_per_frame", frames ? cpu_ms / frames : NAN}};
  }
};

struct Scenario {
  std::string name;
  nv::RenderSettings render;
};

std::vector<Scenario> scenarios(const std::string& which) {
  std::vector<Scenario> out;
  if (which == "realistic" || which == "all") out.push_back({"realistic", nv::RenderSettings()});
  if (which == "low_contrast" || which == "all") {
    nv::RenderSettings s;
    s.saturation = {0.3, 0.45};  // faded print
    s.exposure = {0.45, 0.65};   // dim hall
    s.read_noise_dn = {2.0, 3.0};
    out.push_back({"low_contrast", s});
  }
  return out;
}

void print_row(const std::string& what, const Stats& s) {
  if (s.frames == 0) return;
  std::printf("  %-32s %5d %6.1f%% %5d  %7.4f %7.4f %7.4f  %8.2f %8.2f\n", what.c_str(), s.frames, s.rate(),
              s.wrong, s.rms(), s.percentile(0.95), s.max(), s.frames ? s.wall_ms / s.frames : NAN,
              s.frames ? s.cpu_ms / s.frames : NAN);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Marker detector benchmark against findChessboardCornersSB on rendered frames"};
  int frames = 20;
  bool sb_accuracy = false, sb_exhaustive = false, no_baseline = false;
  std::uint64_t seed = 1;
  bool json = false;
  std::string which = "all";
  app.add_option("--frames", frames, "frames per scenario and resolution")->check(CLI::Range(1, 100000));
  app.add_option("--seed", seed, "first seed");
  app.add_flag("--json", json, "print JSON instead of a table");
  app.add_option("--scenario", which, "realistic, low_contrast or all")
      ->check(CLI::IsMember({"realistic", "low_contrast", "all"}));
  app.add_flag("--sb-accuracy", sb_accuracy, "findChessboardCornersSB with CALIB_CB_ACCURACY");
  app.add_flag("--sb-exhaustive", sb_exhaustive, "findChessboardCornersSB with CALIB_CB_EXHAUSTIVE");
  app.add_flag("--no-baseline", no_baseline, "skip findChessboardCornersSB (for long runs of ours)");
  CLI11_PARSE(app, argc, argv);

  cv::setNumThreads(1);
  const nv::Checkerboard board = naoloop::camera::load_default_checkerboard();
  const nv::CameraIntrinsics top =
      naoloop::camera::load_camera(naoloop::camera::default_camera_path(), "top");
  const nv::CameraIntrinsics bottom =
      naoloop::camera::load_camera(naoloop::camera::default_camera_path(), "bottom");
  const nv::MarkerDetector ours(board.pattern(), nv::detector_settings_for(board));
  const cv::Size pattern(board.pattern().cols, board.pattern().rows);
  const int sb_flags = cv::CALIB_CB_NORMALIZE_IMAGE | (sb_accuracy ? cv::CALIB_CB_ACCURACY : 0) |
                       (sb_exhaustive ? cv::CALIB_CB_EXHAUSTIVE : 0);
  std::string sb_name = "findChessboardCornersSB";
  if (sb_accuracy) sb_name += "+ACC";
  if (sb_exhaustive) sb_name += "+EXH";

  nlohmann::json report = nlohmann::json::array();
  if (!json) {
    std::printf("machine: %u hardware threads, OpenCV threads 1\n", std::thread::hardware_concurrency());
    std::printf(
        "%d frames per row; seeded views: camera 0.45-0.50 m high, board 0.5-0.7 m ahead, roll +-25 deg,\n"
        "heading +-20 deg, depression +-12 deg around the board; top and bottom camera alternate.\n",
        frames);
    std::printf("  %-32s %5s %7s %5s  %7s %7s %7s  %8s %8s\n", "detector", "n", "found", "wrong", "rms_px",
                "p95_px", "max_px", "wall_ms", "cpu_ms");
  }
  for (const Scenario& sc : scenarios(which)) {
    for (const auto& [w, h] : {std::pair{320, 240}, {640, 480}, {1280, 960}}) {
      const nv::CameraIntrinsics cam_top = top.scaled_to(w, h), cam_bottom = bottom.scaled_to(w, h);
      const nv::BoardRenderer render_top(board, cam_top), render_bottom(board, cam_bottom);
      std::mt19937_64 rng(seed * 7919 + static_cast<std::uint64_t>(w));
      Stats a, b;
      double render_ms = 0.0;
      for (int i = 0; i < frames; ++i) {
        const bool use_top = i % 2 == 0;
        const nv::BoardRenderer& renderer = use_top ? render_top : render_bottom;
        const auto pose = nv::sample_calibration_view(rng, board, renderer.camera());
        if (!pose) continue;
        const double r0 = wall_ms();
        const nv::RenderedFrame f = renderer.render(*pose, sc.render, seed + static_cast<std::uint64_t>(i));
        render_ms += wall_ms() - r0;

        // Ours.
        double t0 = wall_ms(), c0 = thread_cpu_ms();
        const nv::Detection d = ours.detect(f.bgr);
        a.wall_ms += wall_ms() - t0;
        a.cpu_ms += thread_cpu_ms() - c0;
        a.frames++;
        if (d.found) {
          a.found++;
          std::vector<double> e;
          for (std::size_t k = 0; k < d.corners.size(); ++k)
            e.push_back(cv::norm(d.corners[k] - f.corners_px[k]));
          if (*std::max_element(e.begin(), e.end()) > 1.0) {
            a.wrong++;
          } else {
            a.errors.insert(a.errors.end(), e.begin(), e.end());
          }
        }

        // OpenCV on the grayscale of the same frame.
        if (no_baseline) continue;
        cv::Mat gray;
        cv::cvtColor(f.bgr, gray, cv::COLOR_BGR2GRAY);
        std::vector<cv::Point2f> sb;
        t0 = wall_ms();
        c0 = thread_cpu_ms();
        const bool ok = cv::findChessboardCornersSB(gray, pattern, sb, sb_flags);
        b.wall_ms += wall_ms() - t0;
        b.cpu_ms += thread_cpu_ms() - c0;
        b.frames++;
        if (ok && sb.size() == f.corners_px.size()) {
          b.found++;
          std::vector<double> e;
          for (const auto& p : sb) {
            double best = 1e18;
            for (const auto& q : f.corners_px) best = std::min(best, cv::norm(cv::Point2d(p) - q));
            e.push_back(best);
          }
          if (*std::max_element(e.begin(), e.end()) > 1.0) {
            b.wrong++;
          } else {
            b.errors.insert(b.errors.end(), e.begin(), e.end());
          }
        }
      }
      const double ratio_rms = a.rms() / b.rms();
      const double ratio_time = (a.wall_ms / std::max(a.frames, 1)) / (b.wall_ms / std::max(b.frames, 1));
      const double ratio_rate = b.rate() > 0.0 ? a.rate() / b.rate() : NAN;
      if (json) {
        report.push_back({{"scenario", sc.name},
                          {"width", w},
                          {"height", h},
                          {"render_ms_per_frame", render_ms / std::max(a.frames, 1)},
                          {"naoloop", a.to_json()},
                          {"findChessboardCornersSB_gray", b.to_json()},
                          {"sb_flags", sb_flags},
                          {"ratio_rms_ours_over_sb", ratio_rms},
                          {"ratio_time_ours_over_sb", ratio_time},
                          {"ratio_rate_ours_over_sb", ratio_rate}});
      } else {
        std::printf("%s %dx%d (render %.1f ms/frame)\n", sc.name.c_str(), w, h,
                    render_ms / std::max(a.frames, 1));
        print_row("naoloop (colour)", a);
        print_row(sb_name + " (gray)", b);
        if (b.frames > 0) {
          const auto ratio = [](double r) {
            return std::isfinite(r) ? "x" + std::to_string(r).substr(0, 5) : std::string("n/a");
          };
          std::printf("  ours/SB: rms %s, time %s, detection rate %s\n", ratio(ratio_rms).c_str(),
                      ratio(ratio_time).c_str(), ratio(ratio_rate).c_str());
        }
      }
      std::fflush(stdout);
    }
  }
  if (json) std::cout << report.dump(2) << "\n";
  return 0;
}
