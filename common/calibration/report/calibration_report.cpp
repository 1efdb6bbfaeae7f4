#include "calibration/report/calibration_report.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "calibration/core/backlash.h"
#include "calibration/report/report_plots.h"
#include "calibration/vision/image_file.h"
#include "platform/plot/plot.h"
#include "platform/util/format.h"

namespace naoloop::report {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 180.0 / M_PI;

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string fmt(double value, int precision = 3);

// The wear list: each joint's measured play with its standard deviation, joints above the
// threshold marked for replacement.
void write_backlash_table(std::ostream& h, const calibration::BacklashReport& b,
                          const std::optional<calibration::BacklashVector>& truth) {
  if (!b.estimated) return;
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  h << "<h2>Joint play (backlash)</h2>\n<p class=\"note\">Half-width of each joint's gear play, measured "
       "from poses reached from below and from above; joints above "
    << fmt(b.wear_threshold_rad * kDeg, 2)
    << " deg by more than two standard deviations are worn (replace them).</p>\n<table>\n<tr><th>joint</th>"
    << "<th>play deg</th><th>std deg</th>" << (truth ? "<th>true deg</th>" : "") << "<th>state</th></tr>\n";
  for (int k = 0; k < calibration::kNumBacklashJoints; ++k) {
    const char* name = calibration::kParamNames[calibration::kBacklashJointParams[k]];
    if (!b.observable[k]) {
      h << "<tr><td>" << name << "</td><td colspan=\"" << (truth ? 4 : 3)
        << "\">not observable with these samples</td></tr>\n";
      continue;
    }
    const bool worn = calibration::is_worn(b.value_rad[k], b.std_rad[k], b.wear_threshold_rad);
    h << "<tr" << (worn ? " class=\"rejected\"" : "") << "><td>" << name << "</td><td class=\"num\">"
      << fmt(b.value_rad[k] * kDeg) << "</td><td class=\"num\">" << fmt(b.std_rad[k] * kDeg) << "</td>";
    if (truth) h << "<td class=\"num\">" << fmt((*truth)[k] * kDeg) << "</td>";
    h << "<td>" << (worn ? "worn: replace" : "ok") << "</td></tr>\n";
  }
  h << "</table>\n";
}

std::string fmt(double value, int precision) { return util::format_fixed_or_na(value, precision); }

// A file name part made of [A-Za-z0-9_-] only.
std::string file_safe(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "sample" : out;
}

// Writes `bytes` to a temporary file beside `path` and renames it over `path`.
void write_file(const fs::path& path, const std::string& bytes) {
  const fs::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

void write_png(const fs::path& path, const cv::Mat& image) { plot::write_png(path.string(), image); }

const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1400px; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
h3 { font-size: 1.0em; margin-bottom: 0.3em; }
table { border-collapse: collapse; margin: 0.5em 0; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; }
th { background: #f0f0f0; text-align: left; }
td.num { text-align: right; font-family: monospace; }
.accepted { background: #e3f5e1; border: 1px solid #6a6; padding: 0.6em 1em; }
.rejected { background: #fbe4e4; border: 1px solid #c66; padding: 0.6em 1em; }
.missing { color: #b00; font-weight: bold; }
.sample { display: inline-block; vertical-align: top; margin: 0 1em 1.2em 0; }
.sample img { border: 1px solid #ccc; max-width: 100%; }
.note { color: #555; }
.key-d { color: #0a0; font-weight: bold; }
.key-b { color: #e00; font-weight: bold; }
.key-a { color: #03e; font-weight: bold; }
)";

// The page's head: title, robot, session, when, and the notes under the header.
void write_header(std::ostringstream& h, const ReportOptions& o, const std::string& robot,
                  const calibration::SampleSet& samples) {
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape(o.title)
    << " - " << escape(robot) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  h << "<h1>" << escape(o.title) << "</h1>\n<p>robot <b>" << escape(robot) << "</b>";
  if (!o.session_id.empty()) h << ", session <b>" << escape(o.session_id) << "</b>";
  {
    const std::time_t t = std::time(nullptr);
    char when[32];
    std::strftime(when, sizeof(when), "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
    h << "; " << samples.samples.size() << " samples; written " << when << "</p>\n";
  }
  h << "<p class=\"note\">before: " << escape(o.before_label) << "; after: the estimate. Angles in degrees; "
    << "true angle = measured + offset.</p>\n";
  for (const auto& note : o.notes) h << "<p class=\"note\">" << escape(note) << "</p>\n";
}

void write_verdict(std::ostringstream& h, const calibration::CalibrationResult& result,
                   const ReportFigures& figures) {
  h << "<h2>Verdict</h2>\n<div class=\"" << (result.verdict.accepted ? "accepted" : "rejected") << "\"><b>"
    << (result.verdict.accepted ? "accepted" : "rejected") << "</b>";
  if (!result.verdict.reasons.empty()) {
    h << "<ul>\n";
    for (const auto& reason : result.verdict.reasons) h << "<li>" << escape(reason) << "</li>\n";
    h << "</ul>";
  }
  h << "</div>\n<table>\n"
    << "<tr><th>reprojection rms, before</th><td class=\"num\">" << fmt(figures.rms_before_px)
    << " px</td></tr>\n"
    << "<tr><th>reprojection rms, after</th><td class=\"num\">" << fmt(figures.rms_after_px)
    << " px</td></tr>\n"
    << "<tr><th>largest corner error, after</th><td class=\"num\">" << fmt(figures.max_after_px)
    << " px</td></tr>\n";
  if (result.residuals > 0) {
    h << "<tr><th>solver</th><td>" << escape(result.termination) << ", " << result.starts_tried
      << " start(s), " << result.residuals << " residuals, " << result.free_parameters
      << " parameters, condition number " << fmt(result.condition_number, 0) << ", reduced chi2 "
      << fmt(result.reduced_chi2) << "</td></tr>\n";
  }
  if (!result.hip_yaw_pitch_model.empty()) {
    h << "<tr><th>HipYawPitch</th><td>" << escape(result.hip_yaw_pitch_model) << "</td></tr>\n";
  }
  h << "</table>\n";
  for (const auto& note : result.notes) h << "<p class=\"note\">" << escape(note) << "</p>\n";
}

void write_parameters(std::ostringstream& h, const calibration::CalibrationResult& result,
                      const calibration::ParamVector& before_rad, const ReportOptions& o) {
  h << "<h2>Parameters</h2>\n<table>\n<tr><th>parameter</th><th>before deg</th><th>estimate deg</th>"
    << "<th>sigma deg</th><th>change deg</th>";
  if (o.truth_rad) h << "<th>true deg</th><th>error deg</th><th>|error| / sigma</th>";
  h << "</tr>\n";
  std::string fixed;
  for (int p = 0; p < calibration::kNumParams; ++p) {
    if (!result.enabled[p]) {
      fixed += (fixed.empty() ? "" : ", ") + std::string(calibration::kParamNames[p]);
      continue;
    }
    const double est = result.estimate_rad[p];
    h << "<tr><td>" << calibration::kParamNames[p] << "</td><td class=\"num\">" << fmt(before_rad[p] * kDeg)
      << "</td><td class=\"num\">" << fmt(est * kDeg) << "</td><td class=\"num\">"
      << fmt(result.std_rad[p] * kDeg) << "</td><td class=\"num\">" << fmt((est - before_rad[p]) * kDeg)
      << "</td>";
    if (o.truth_rad) {
      const double error = est - (*o.truth_rad)[p];
      h << "<td class=\"num\">" << fmt((*o.truth_rad)[p] * kDeg) << "</td><td class=\"num\">"
        << fmt(error * kDeg) << "</td><td class=\"num\">" << fmt(std::abs(error) / result.std_rad[p], 2)
        << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n";
  if (!fixed.empty()) h << "<p class=\"note\">not estimated (held at 0): " << escape(fixed) << "</p>\n";
}

void write_ground_projection(std::ostringstream& h, const ReportOptions& o) {
  h << "<h2>Ground projection</h2>\n";
  if (!o.ground.empty()) {
    h << "<p class=\"note\">A ground point straight ahead, seen with the true parameters and projected back "
         "to "
         "the ground with the before and the estimated ones (simulation: the truth is known).</p>\n"
      << "<table>\n<tr><th>camera</th><th>distance m</th><th>error before mm</th><th>error after "
         "mm</th></tr>\n";
    for (const auto& g : o.ground) {
      h << "<tr><td>" << escape(g.camera) << "</td><td class=\"num\">" << fmt(g.distance_m, 1)
        << "</td><td class=\"num\">" << fmt(g.before_error_m * 1000, 1) << "</td><td class=\"num\">"
        << fmt(g.after_error_m * 1000, 1) << "</td></tr>\n";
    }
    h << "</table>\n";
  } else {
    h << "<p class=\"note\">Against a known truth: not available (no truth for a real robot). The per-sample "
         "table gives where the detected corners' rays meet the ground against the corners' known "
         "places.</p>\n";
  }
}

void write_sample_table(std::ostringstream& h, const ReportFigures& figures, int missing) {
  h << "<h2>Residuals per sample</h2>\n";
  if (missing > 0) {
    h << "<p class=\"missing\">" << missing << " of " << figures.samples.size()
      << " samples have no stored image: their corners are drawn on a grey canvas of the image size.</p>\n";
  }
  h << "<p><img src=\"rms_per_sample.png\" alt=\"rms per sample, before and after\"> "
       "<img src=\"corner_residuals.png\" alt=\"corner residuals after calibration\"></p>\n";
  h << "<table>\n<tr><th>sample</th><th>camera</th><th>corners</th><th>rms before px</th><th>rms after "
       "px</th>"
       "<th>max after px</th><th>ground rms before mm</th><th>ground rms after mm</th><th>image</th></tr>\n";
  for (const SampleFigure& f : figures.samples) {
    h << "<tr><td><a href=\"#sample-" << escape(file_safe(f.id)) << "\">" << escape(f.id) << "</a></td><td>"
      << escape(f.camera) << "</td><td class=\"num\">" << f.corners.size() << "</td><td class=\"num\">"
      << fmt(f.rms_before_px) << "</td><td class=\"num\">" << fmt(f.rms_after_px) << "</td><td class=\"num\">"
      << fmt(f.max_after_px) << "</td><td class=\"num\">" << fmt(f.ground_rms_before_m * 1000, 1)
      << "</td><td class=\"num\">" << fmt(f.ground_rms_after_m * 1000, 1) << "</td><td>"
      << (f.image_missing ? "<span class=\"missing\">missing</span>"
                          : std::to_string(f.width_px) + "x" + std::to_string(f.height_px))
      << "</td></tr>\n";
  }
  h << "</table>\n";
}

void write_images(std::ostringstream& h, const ReportFigures& figures) {
  h << "<h2>Images</h2>\n<p><span class=\"key-d\">+ green cross</span>: detected corner; "
       "<span class=\"key-b\">o red circle</span>: predicted with the before parameters (line from the "
       "detected "
       "corner); <span class=\"key-a\">o blue circle</span>: predicted with the estimate.</p>\n";
  for (const SampleFigure& f : figures.samples) {
    h << "<div class=\"sample\" id=\"sample-" << escape(file_safe(f.id)) << "\">\n<h3>" << escape(f.id)
      << " (" << escape(f.camera) << " camera): rms " << fmt(f.rms_before_px, 2) << " px before, "
      << fmt(f.rms_after_px, 2) << " px after"
      << (f.image_missing ? " <span class=\"missing\">image missing</span>" : "") << "</h3>\n"
      << "<img src=\"" << escape(f.image_file) << "\" alt=\"sample " << escape(f.id) << "\">\n"
      << "<details><summary>corner residuals (" << f.corners.size() << ")</summary>\n<table>\n"
      << "<tr><th>corner</th><th>detected u</th><th>detected v</th><th>after du</th><th>after dv</th>"
         "<th>|after| px</th><th>|before| px</th><th>ground after mm</th></tr>\n";
    for (const CornerFigure& c : f.corners) {
      const Eigen::Vector2d r = c.after_px - c.detected_px;
      h << "<tr><td class=\"num\">" << c.id << "</td><td class=\"num\">" << fmt(c.detected_px.x(), 2)
        << "</td><td class=\"num\">" << fmt(c.detected_px.y(), 2) << "</td><td class=\"num\">" << fmt(r.x())
        << "</td><td class=\"num\">" << fmt(r.y()) << "</td><td class=\"num\">" << fmt(r.norm())
        << "</td><td class=\"num\">" << fmt((c.before_px - c.detected_px).norm(), 2)
        << "</td><td class=\"num\">" << fmt(c.ground_after_m * 1000, 1) << "</td></tr>\n";
    }
    h << "</table>\n</details>\n</div>\n";
  }
}

}  // namespace

ReportFigures write_calibration_report(const std::string& dir, const calibration::CalibrationSetup& setup,
                                       const calibration::SampleSet& samples,
                                       const std::vector<cv::Mat>& images,
                                       const calibration::ParamVector& before_rad,
                                       const calibration::CalibrationResult& result, const ReportOptions& o) {
  ReportFigures figures = compute_report_figures(setup, samples, before_rad, result.estimate_rad, o.feet);
  const fs::path root(dir);
  std::error_code ec;
  fs::create_directories(root, ec);
  if (!fs::is_directory(root)) throw std::runtime_error("cannot create the report directory " + dir);

  // Figures first, the page last.
  int missing = 0;
  for (std::size_t i = 0; i < figures.samples.size(); ++i) {
    SampleFigure& f = figures.samples[i];
    const cv::Mat none;
    const cv::Mat& image = i < images.size() ? images[i] : none;
    f.image_missing = image.empty();
    if (f.image_missing) ++missing;
    char prefix[32];
    std::snprintf(prefix, sizeof(prefix), "sample_%03zu_", i);
    f.image_file = prefix + file_safe(f.id) + ".png";
    write_png(root / f.image_file, draw_sample_image(image, f));
    figures.files.push_back((root / f.image_file).string());
  }
  write_png(root / "rms_per_sample.png", draw_rms_chart(figures));
  figures.files.push_back((root / "rms_per_sample.png").string());
  write_png(root / "corner_residuals.png", draw_residual_scatter(figures));
  figures.files.push_back((root / "corner_residuals.png").string());

  const std::string robot = o.robot_id.empty() ? samples.robot_id : o.robot_id;
  std::ostringstream h;
  write_header(h, o, robot, samples);
  write_verdict(h, result, figures);
  write_parameters(h, result, before_rad, o);
  write_backlash_table(h, result.backlash, o.backlash_truth_rad);
  write_ground_projection(h, o);
  write_sample_table(h, figures, missing);
  write_images(h, figures);
  h << "</body>\n</html>\n";
  figures.index_html = (root / "index.html").string();
  write_file(figures.index_html, h.str());
  figures.files.push_back(figures.index_html);
  return figures;
}

std::vector<cv::Mat> load_sample_images(const calibration::SampleSet& samples, const std::string& base_dir) {
  std::vector<cv::Mat> images;
  for (const auto& s : samples.samples) {
    if (s.image_path.empty()) {
      images.emplace_back();
      continue;
    }
    const fs::path path =
        fs::path(s.image_path).is_absolute() ? fs::path(s.image_path) : fs::path(base_dir) / s.image_path;
    if (!fs::exists(path)) {
      images.emplace_back();
      continue;
    }
    images.push_back(vision::read_image_file(path.string()));  // a damaged file: util::InputError
  }
  return images;
}

}  // namespace naoloop::report
