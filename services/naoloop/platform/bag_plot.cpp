#include "bag_plot.h"

#include <algorithm>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "command.h"
#include "platform/dds/field_path.h"
#include "platform/dds/raw_topics.h"
#include "platform/dds/topics.h"
#include "platform/plot/plot.h"
#include "platform/plot/time_series.h"
#include "platform/recording/mcap_reader.h"
#include "platform/util/input_error.h"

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

// The recorded topic to plot: its reader, channel and schema (a project type in CDR).
struct RecordedTopic {
  std::unique_ptr<recording::McapReader> reader;
  const recording::Channel* channel = nullptr;
  const recording::Schema* schema = nullptr;
};

RecordedTopic open_topic(const PlotOptions& o) {
  RecordedTopic t;
  try {
    t.reader = std::make_unique<recording::McapReader>(o.file);
  } catch (const recording::McapError& e) {
    throw util::InputError(o.file, "", e.what());
  }
  t.channel = t.reader->channel_for_topic(o.topic);
  if (t.channel == nullptr) {
    if (const auto* spec = dds::find_topic(o.topic)) t.channel = t.reader->channel_for_topic(spec->name);
  }
  if (t.channel == nullptr) {
    std::vector<std::string> names;
    for (const auto& [id, c] : t.reader->channels()) names.push_back(c.topic);
    throw util::InputError("--topic", "",
                           "no topic '" + o.topic + "' in " + o.file + "; it holds: " + joined(names, 64));
  }
  t.schema = t.reader->schema_of(*t.channel);
  if (t.schema == nullptr || t.channel->message_encoding != "cdr" || !dds::has_raw_type(t.schema->name)) {
    throw util::InputError("--topic", "",
                           t.channel->topic + " is not recorded as one of the project's types (CDR)");
  }
  return t;
}

// What the messages of the topic gave: one series per (robot, field), in order of first appearance.
struct Collected {
  std::vector<Series> series;
  std::map<std::pair<std::string, std::size_t>, std::size_t> index_of;
  std::set<std::string> robots;
  std::vector<bool> field_seen;  // the path exists in some message
  std::optional<json> first;     // of the chosen robot, for messages naming fields
  std::uint64_t messages = 0, chosen = 0;
  std::map<std::string, std::uint64_t> index_in_robot;  // each robot's messages, counted from 0
  bool has_cycle = true;                                // every chosen message names its cycle
  std::uint64_t x0 = std::numeric_limits<std::uint64_t>::max();
  std::vector<std::vector<std::uint64_t>> stamps;  // per series, before they become seconds
};

// The message's cycle (cycle or sequence_number), or -1.
double cycle_of(const json& message) {
  for (const char* key : {"cycle", "sequence_number"}) {
    if (const auto it = message.find(key); it != message.end() && it->is_number()) return it->get<double>();
  }
  return -1.0;
}

void add_message(const PlotOptions& o, const std::vector<dds::FieldPath>& paths, const json& message,
                 std::uint64_t log_time_ns, Collected& c) {
  ++c.messages;
  const std::string robot = message.value("robot_id", "");
  c.robots.insert(robot);
  if (!o.robot.empty() && robot != o.robot) return;
  ++c.chosen;
  if (!c.first) c.first = message;
  const std::uint64_t index = c.index_in_robot[robot]++;
  const double cycle = cycle_of(message);
  if (cycle < 0) c.has_cycle = false;
  std::uint64_t stamp_ns = log_time_ns;
  if (const auto it = message.find("stamp_ns"); it != message.end() && it->is_number_unsigned()) {
    stamp_ns = it->get<std::uint64_t>();
  }
  for (std::size_t f = 0; f < paths.size(); ++f) {
    if (paths[f].find_in(message) != nullptr) c.field_seen[f] = true;
    const auto value = paths[f].number_in(message);
    if (!value) continue;
    const auto key = std::make_pair(robot, f);
    auto it = c.index_of.find(key);
    if (it == c.index_of.end()) {
      it = c.index_of.emplace(key, c.series.size()).first;
      c.series.push_back({robot, f, {}, {}});
      c.stamps.emplace_back();
    }
    Series& s = c.series[it->second];
    s.x.push_back(o.x == "cycle" ? cycle : static_cast<double>(index));
    s.value.push_back(*value);
    c.stamps[it->second].push_back(stamp_ns);
    c.x0 = std::min(c.x0, stamp_ns);
  }
}

Collected collect(const PlotOptions& o, const std::vector<dds::FieldPath>& paths, const RecordedTopic& t) {
  Collected c;
  c.field_seen.assign(paths.size(), false);
  try {
    t.reader->for_each_message({t.channel->topic}, [&](const recording::MessageView& m) {
      add_message(o, paths, dds::raw_to_json(t.schema->name, m.data, m.size), m.log_time_ns, c);
    });
  } catch (const recording::McapError& e) {
    throw util::InputError(o.file, "", e.what());
  }
  return c;
}

// Refuses what cannot be drawn: no message, no message of the robot, a field absent or not numeric,
// --x cycle on a topic without cycles.
void check_collected(const PlotOptions& o, const std::vector<dds::FieldPath>& paths, const RecordedTopic& t,
                     const Collected& c) {
  const std::string& topic = t.channel->topic;
  if (c.messages == 0) throw util::InputError("--topic", "", topic + " has no messages in " + o.file);
  if (c.chosen == 0) {
    throw util::InputError("--robot", "",
                           "no message of robot '" + o.robot + "' on " + topic + "; robots: " +
                               joined(std::vector<std::string>(c.robots.begin(), c.robots.end()), 64));
  }
  for (std::size_t f = 0; f < paths.size(); ++f) {
    const bool plotted =
        std::any_of(c.series.begin(), c.series.end(), [&](const Series& s) { return s.field == f; });
    if (plotted) continue;
    if (c.field_seen[f]) {
      throw util::InputError("--field", "", "'" + paths[f].text() + "' of " + topic + " is not numeric");
    }
    throw util::InputError("--field", "",
                           "no field '" + paths[f].text() + "' in " + topic + " (" + t.schema->name +
                               "); its numeric fields: " + joined(dds::numeric_paths(*c.first), 80));
  }
  if (o.x == "cycle" && !c.has_cycle) {
    throw util::InputError("--x", "", topic + " has no cycle or sequence_number field; use stamp or index");
  }
}

// --x stamp: seconds since the first plotted message.
void stamps_to_seconds(Collected& c) {
  for (std::size_t i = 0; i < c.series.size(); ++i) {
    for (std::size_t k = 0; k < c.stamps[i].size(); ++k) {
      c.series[i].x[k] = static_cast<double>(c.stamps[i][k] - c.x0) * 1e-9;
    }
  }
}

int run_plot(const PlotOptions& o) {
  std::vector<dds::FieldPath> paths;
  for (const auto& f : o.fields) paths.emplace_back(f, "--field");
  const RecordedTopic t = open_topic(o);
  Collected c = collect(o, paths, t);
  check_collected(o, paths, t, c);
  if (o.x == "stamp") stamps_to_seconds(c);

  plot::PlotPanel panel;
  panel.title = t.channel->topic + (o.robot.empty() ? "" : " (" + o.robot + ")") + "  [" + o.file + "]";
  panel.x_label = o.x == "stamp" ? "time (s)" : o.x == "cycle" ? "cycle" : "message";
  const bool name_robots = o.robot.empty() && c.robots.size() > 1;
  std::size_t points = 0;
  for (std::size_t i = 0; i < c.series.size(); ++i) {
    const Series& s = c.series[i];
    plot::PlotSeries p;
    p.name = (name_robots ? s.robot + ": " : "") + paths[s.field].text();
    p.colour = plot::palette(i);  // the palette every picture of the project uses
    p.t_s = s.x;
    p.value = s.value;
    points += s.value.size();
    panel.series.push_back(std::move(p));
  }
  plot::write_png(o.out, plot::draw_time_series({panel}, {}, o.width_px, o.height_px));
  std::cout << "naoloop bag plot: " << points << " points in " << c.series.size() << " series of "
            << t.channel->topic << " to " << o.out << "\n";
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
