#include "bag_plot.h"

#include <algorithm>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include "command.h"
#include "platform/dds/field_path.h"
#include "platform/dds/raw_topics.h"
#include "platform/dds/topics.h"
#include "platform/recording/mcap_reader.h"
#include "platform/util/input_error.h"
#include "walk_plot.h"

namespace naoloop::cli {
namespace {

using json = nlohmann::ordered_json;

struct PlotOptions {
  std::string file;
  std::string topic;
  std::vector<std::string> fields;
  std::string robot;
  std::string x = "stamp";
  std::string out;
  int width_px = 1200;
  int height_px = 420;
};

// Distinct colours (BGR) for the series, in order.
const cv::Scalar kPalette[] = {{0, 0, 230},  {230, 60, 0}, {0, 150, 0},   {200, 0, 200}, {0, 140, 255},
                               {120, 80, 0}, {80, 80, 80}, {200, 160, 0}, {60, 60, 160}, {0, 200, 200}};

std::string joined(const std::vector<std::string>& names, std::size_t at_most) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < at_most; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > at_most) out += ", ... (" + std::to_string(names.size() - at_most) + " more)";
  return out;
}

struct Series {
  std::string robot;
  std::size_t field = 0;
  std::vector<double> x, value;
};

int run_plot(const PlotOptions& o) {
  std::vector<dds::FieldPath> paths;
  for (const auto& f : o.fields) paths.emplace_back(f, "--field");
  std::unique_ptr<recording::McapReader> reader;
  try {
    reader = std::make_unique<recording::McapReader>(o.file);
  } catch (const recording::McapError& e) {
    throw util::InputError(o.file, "", e.what());
  }
  const recording::Channel* channel = reader->channel_for_topic(o.topic);
  if (channel == nullptr) {
    if (const auto* spec = dds::find_topic(o.topic)) channel = reader->channel_for_topic(spec->name);
  }
  if (channel == nullptr) {
    std::vector<std::string> names;
    for (const auto& [id, c] : reader->channels()) names.push_back(c.topic);
    throw util::InputError("--topic", "",
                           "no topic '" + o.topic + "' in " + o.file + "; it holds: " + joined(names, 64));
  }
  const recording::Schema* schema = reader->schema_of(*channel);
  if (schema == nullptr || channel->message_encoding != "cdr" || !dds::has_raw_type(schema->name)) {
    throw util::InputError("--topic", "",
                           channel->topic + " is not recorded as one of the project's types (CDR)");
  }

  // One series per (robot, field), in order of first appearance.
  std::vector<Series> series;
  std::map<std::pair<std::string, std::size_t>, std::size_t> index_of;
  std::set<std::string> robots;
  std::vector<bool> field_seen(paths.size(), false);  // the path exists in some message
  std::optional<json> first;                          // of the chosen robot, for messages naming fields
  std::uint64_t messages = 0, chosen = 0;
  std::map<std::string, std::uint64_t> index_in_robot;  // each robot's messages, counted from 0
  bool has_cycle = true;                                // every chosen message names its cycle
  std::uint64_t x0 = std::numeric_limits<std::uint64_t>::max();
  std::vector<std::vector<std::uint64_t>> stamps;  // per series, before they become seconds
  try {
    reader->for_each_message({channel->topic}, [&](const recording::MessageView& m) {
      ++messages;
      const json message = dds::raw_to_json(schema->name, m.data, m.size);
      const std::string robot = message.value("robot_id", "");
      robots.insert(robot);
      if (!o.robot.empty() && robot != o.robot) return;
      ++chosen;
      if (!first) first = message;
      const std::uint64_t index = index_in_robot[robot]++;
      double cycle = -1.0;
      for (const char* key : {"cycle", "sequence_number"}) {
        if (const auto it = message.find(key); it != message.end() && it->is_number()) {
          cycle = it->get<double>();
          break;
        }
      }
      if (cycle < 0) has_cycle = false;
      std::uint64_t stamp_ns = m.log_time_ns;
      if (const auto it = message.find("stamp_ns"); it != message.end() && it->is_number_unsigned()) {
        stamp_ns = it->get<std::uint64_t>();
      }
      for (std::size_t f = 0; f < paths.size(); ++f) {
        if (paths[f].find_in(message) != nullptr) field_seen[f] = true;
        const auto value = paths[f].number_in(message);
        if (!value) continue;
        const auto key = std::make_pair(robot, f);
        auto it = index_of.find(key);
        if (it == index_of.end()) {
          it = index_of.emplace(key, series.size()).first;
          series.push_back({robot, f, {}, {}});
          stamps.emplace_back();
        }
        Series& s = series[it->second];
        s.x.push_back(o.x == "cycle" ? cycle : static_cast<double>(index));
        s.value.push_back(*value);
        stamps[it->second].push_back(stamp_ns);
        x0 = std::min(x0, stamp_ns);
      }
    });
  } catch (const recording::McapError& e) {
    throw util::InputError(o.file, "", e.what());
  }
  if (messages == 0) throw util::InputError("--topic", "", channel->topic + " has no messages in " + o.file);
  if (chosen == 0) {
    throw util::InputError("--robot", "",
                           "no message of robot '" + o.robot + "' on " + channel->topic + "; robots: " +
                               joined(std::vector<std::string>(robots.begin(), robots.end()), 64));
  }
  for (std::size_t f = 0; f < paths.size(); ++f) {
    const bool plotted =
        std::any_of(series.begin(), series.end(), [&](const Series& s) { return s.field == f; });
    if (plotted) continue;
    if (field_seen[f]) {
      throw util::InputError("--field", "",
                             "'" + paths[f].text() + "' of " + channel->topic + " is not numeric");
    }
    throw util::InputError("--field", "",
                           "no field '" + paths[f].text() + "' in " + channel->topic + " (" + schema->name +
                               "); its numeric fields: " + joined(dds::numeric_paths(*first), 80));
  }
  if (o.x == "cycle" && !has_cycle) {
    throw util::InputError("--x", "",
                           channel->topic + " has no cycle or sequence_number field; use stamp or index");
  }
  if (o.x == "stamp") {
    for (std::size_t i = 0; i < series.size(); ++i) {
      for (std::size_t k = 0; k < stamps[i].size(); ++k) {
        series[i].x[k] = static_cast<double>(stamps[i][k] - x0) * 1e-9;
      }
    }
  }

  PlotPanel panel;
  panel.title = channel->topic + (o.robot.empty() ? "" : " (" + o.robot + ")") + "  [" + o.file + "]";
  panel.x_label = o.x == "stamp" ? "time (s)" : o.x == "cycle" ? "cycle" : "message";
  const bool name_robots = o.robot.empty() && robots.size() > 1;
  std::size_t points = 0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    PlotSeries p;
    p.name = (name_robots ? s.robot + ": " : "") + paths[s.field].text();
    p.colour = kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))];
    p.t_s = s.x;
    p.value = s.value;
    points += s.value.size();
    panel.series.push_back(std::move(p));
  }
  write_png(o.out, draw_time_series({panel}, {}, o.width_px, o.height_px));
  std::cout << "naoloop bag plot: " << points << " points in " << series.size() << " series of "
            << channel->topic << " to " << o.out << "\n";
  return kOk;
}

}  // namespace

void add_bag_plot_command(CLI::App& bag, int& exit_code) {
  auto o = std::make_shared<PlotOptions>();
  auto* cmd = bag.add_subcommand("plot", "plot numeric fields of one recorded topic as PNG");
  cmd->add_option("file", o->file, "the MCAP file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--topic", o->topic, "the topic (full or short name)")->required();
  cmd->add_option("--field", o->fields,
                  "a numeric field: a.b, a[3] (an array element or the 4th member of a map), "
                  "a[name=x] (repeat for more series)")
      ->required()
      ->take_all();
  cmd->add_option("--robot", o->robot, "only this robot's messages (default: every robot, a series each)");
  cmd->add_option("--x", o->x,
                  "stamp: seconds from the first message by its stamp_ns (default); index: the robot's "
                  "message count; cycle: its cycle or sequence_number (simulated time in lockstep)")
      ->check(CLI::IsMember({"stamp", "index", "cycle"}));
  cmd->add_option("--out", o->out, "the PNG to write")->required();
  cmd->add_option("--width-px", o->width_px, "image width (default 1200)")->check(CLI::Range(320, 8000));
  cmd->add_option("--height-px", o->height_px, "image height (default 420)")->check(CLI::Range(200, 8000));
  cmd->callback([o, &exit_code] { exit_code = run_plot(*o); });
}

}  // namespace naoloop::cli
