// naoloop bag: looks into MCAP recordings.
//
//   naoloop bag info FILE [--json]                  duration, topics, types, counts, size
//   naoloop bag export FILE --topic T --csv OUT     one CSV row per message, one column per field
//   naoloop bag check FILE                          CRCs, indexes and statistics against the data
//   naoloop bag recover FILE [-o OUT]               rebuilds a file cut short (FILE or FILE.part) or
//                                                   with corrupt records, keeping every sound chunk
//   naoloop bag plot FILE --topic T --field F --out P.png   numeric fields as a PNG (bag_plot.h)
#include <sys/stat.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bag_plot.h"
#include "command.h"
#include "platform/dds/raw_topics.h"
#include "platform/dds/topics.h"
#include "platform/recording/mcap_reader.h"
#include "platform_commands.h"

namespace naoloop::cli {
namespace {

using recording::McapError;
using recording::McapReader;

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

// Runs `fn`, reporting a file that is not sound MCAP as bad input.
template <typename Fn>
int as_bad_input_on_mcap_error(Fn&& fn) {
  try {
    return fn();
  } catch (const McapError& e) {
    throw std::invalid_argument(e.what());
  }
}

double duration_s(const recording::Statistics& s) {
  return s.message_count > 1 ? static_cast<double>(s.message_end_time - s.message_start_time) * 1e-9 : 0.0;
}

// --- info ---

struct InfoOptions {
  std::string file;
  bool json = false;
};

nlohmann::ordered_json info_json(const McapReader& reader) {
  const auto& stats = reader.statistics();
  std::uint64_t compressed = 0;
  std::uint64_t uncompressed = 0;
  std::map<std::string, std::uint64_t> compressions;
  for (const auto& c : reader.chunk_indexes()) {
    compressed += c.compressed_size;
    uncompressed += c.uncompressed_size;
    ++compressions[c.compression.empty() ? "none" : c.compression];
  }
  nlohmann::ordered_json topics = nlohmann::ordered_json::array();
  const double duration = duration_s(stats);
  for (const auto& [id, channel] : reader.channels()) {
    const auto* schema = reader.schema_of(channel);
    auto count_it = stats.channel_message_counts.find(id);
    const std::uint64_t count = count_it == stats.channel_message_counts.end() ? 0 : count_it->second;
    topics.push_back(
        {{"topic", channel.topic},
         {"type", schema ? schema->name : ""},
         {"schema_encoding", schema ? schema->encoding : ""},
         {"message_encoding", channel.message_encoding},
         {"message_count", count},
         {"frequency_hz", duration > 0 && count > 1 ? static_cast<double>(count - 1) / duration : 0.0},
         {"metadata", channel.metadata}});
  }
  return {{"file", reader.path()},
          {"size_bytes", reader.file_size()},
          {"library", reader.header().library},
          {"profile", reader.header().profile},
          {"message_count", stats.message_count},
          {"start_ns", stats.message_start_time},
          {"end_ns", stats.message_end_time},
          {"duration_s", duration},
          {"chunks",
           {{"count", reader.chunk_indexes().size()},
            {"compression", compressions},
            {"compressed_bytes", compressed},
            {"uncompressed_bytes", uncompressed}}},
          {"topics", topics}};
}

int run_info(const InfoOptions& options) {
  return as_bad_input_on_mcap_error([&] {
    const McapReader reader(options.file);
    const auto info = info_json(reader);
    if (options.json) {
      std::cout << info.dump(2) << "\n";
      return kOk;
    }
    const auto& chunks = info["chunks"];
    std::string compression;
    for (const auto& [name, count] : chunks["compression"].items()) {
      compression +=
          (compression.empty() ? "" : ", ") + std::to_string(count.get<std::uint64_t>()) + " " + name;
    }
    std::cout << std::fixed << std::setprecision(3);
    std::cout << "file:      " << reader.path() << "\n"
              << "size:      " << static_cast<double>(reader.file_size()) / 1e6 << " MB\n"
              << "library:   " << reader.header().library << "\n"
              << "duration:  " << info["duration_s"].get<double>() << " s\n"
              << "start:     " << reader.statistics().message_start_time << " ns\n"
              << "messages:  " << reader.statistics().message_count << "\n"
              << "chunks:    " << chunks["count"].get<std::uint64_t>() << " (" << compression << ", "
              << static_cast<double>(chunks["uncompressed_bytes"].get<std::uint64_t>()) / 1e6 << " MB -> "
              << static_cast<double>(chunks["compressed_bytes"].get<std::uint64_t>()) / 1e6 << " MB)\n"
              << "topics:\n";
    for (const auto& t : info["topics"]) {
      const auto& metadata = t["metadata"];
      std::cout << "  " << std::left << std::setw(30) << t["topic"].get<std::string>() << std::setw(36)
                << t["type"].get<std::string>() << std::right << std::setw(9)
                << t["message_count"].get<std::uint64_t>() << " msgs " << std::setw(8) << std::setprecision(1)
                << t["frequency_hz"].get<double>() << " Hz  " << metadata.value("reliability", "") << " "
                << metadata.value("durability", "") << "\n"
                << std::setprecision(3);
    }
    return kOk;
  });
}

// --- export ---

struct ExportOptions {
  std::string file;
  std::string topic;
  std::string csv;
};

using Row = std::vector<std::pair<std::string, std::string>>;

void flatten(const nlohmann::ordered_json& value, const std::string& prefix, Row& out) {
  if (value.is_object()) {
    for (const auto& [key, item] : value.items())
      flatten(item, prefix.empty() ? key : prefix + "." + key, out);
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i)
      flatten(value[i], prefix + "[" + std::to_string(i) + "]", out);
  } else if (value.is_string()) {
    out.emplace_back(prefix, value.get<std::string>());
  } else {
    out.emplace_back(prefix, value.dump());
  }
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

int run_export(const ExportOptions& options) {
  return as_bad_input_on_mcap_error([&] {
    const McapReader reader(options.file);
    const recording::Channel* channel = reader.channel_for_topic(options.topic);
    if (channel == nullptr) {
      if (const auto* spec = dds::find_topic(options.topic)) channel = reader.channel_for_topic(spec->name);
    }
    if (channel == nullptr) {
      std::string names;
      for (const auto& [id, c] : reader.channels()) names += "\n  " + c.topic;
      throw std::invalid_argument("no topic '" + options.topic + "' in " + options.file +
                                  "; it holds:" + names);
    }
    const recording::Schema* schema = reader.schema_of(*channel);
    if (schema == nullptr || channel->message_encoding != "cdr") {
      throw std::invalid_argument(channel->topic + " is not recorded as CDR with a schema");
    }
    const auto row_of = [&](const recording::MessageView& m) {
      Row row = {{"log_time_ns", std::to_string(m.log_time_ns)},
                 {"publish_time_ns", std::to_string(m.publish_time_ns)},
                 {"sequence", std::to_string(m.sequence)}};
      flatten(dds::raw_to_json(schema->name, m.data, m.size), "", row);
      return row;
    };
    // Pass 1: the columns, in order of first appearance (sequences can differ in length).
    std::vector<std::string> columns;
    std::map<std::string, std::size_t> column_index;
    reader.for_each_message({channel->topic}, [&](const recording::MessageView& m) {
      for (const auto& [name, value] : row_of(m)) {
        if (column_index.emplace(name, columns.size()).second) columns.push_back(name);
      }
    });
    // Pass 2: the rows.
    std::ofstream out(options.csv);
    if (!out) throw std::runtime_error("cannot write " + options.csv);
    for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << csv_field(columns[i]);
    out << "\n";
    std::uint64_t rows = 0;
    std::vector<std::string> fields(columns.size());
    reader.for_each_message({channel->topic}, [&](const recording::MessageView& m) {
      std::fill(fields.begin(), fields.end(), std::string());
      for (auto& [name, value] : row_of(m)) fields[column_index.at(name)] = std::move(value);
      for (std::size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << csv_field(fields[i]);
      out << "\n";
      ++rows;
    });
    out.close();
    if (!out) throw std::runtime_error("cannot write " + options.csv);
    std::cerr << "naoloop bag export: " << rows << " rows, " << columns.size() << " columns of "
              << channel->topic << " to " << options.csv << "\n";
    return kOk;
  });
}

// --- check ---

struct CheckOptions {
  std::string file;
};

int run_check(const CheckOptions& options) {
  return as_bad_input_on_mcap_error([&] {
    const McapReader reader(options.file);
    const auto v = reader.verify();
    for (const auto& p : v.problems) std::cout << "problem: " << p << "\n";
    std::cout << options.file << ": " << v.chunks << " chunks, " << v.messages << " messages, "
              << (v.ok() ? "sound" : std::to_string(v.problems.size()) + " problems") << "\n";
    return v.ok() ? kOk : kFailed;
  });
}

// --- recover ---

struct RecoverOptions {
  std::string input;
  std::string output;
  bool force = false;
};

int run_recover(const RecoverOptions& options) {
  std::string input = options.input;
  if (!exists(input) && exists(input + ".part")) input += ".part";
  if (!exists(input))
    throw std::invalid_argument("no file " + options.input + " (nor " + options.input + ".part)");
  std::string output = options.output;
  if (output.empty()) {
    const std::string part = ".part";
    const std::string ext = ".mcap";
    if (input.size() > part.size() && input.compare(input.size() - part.size(), part.size(), part) == 0) {
      output = input.substr(0, input.size() - part.size());
    } else if (input.size() > ext.size() && input.compare(input.size() - ext.size(), ext.size(), ext) == 0) {
      output = input.substr(0, input.size() - ext.size()) + ".recovered.mcap";
    } else {
      output = input + ".recovered.mcap";
    }
  }
  if (output == input) throw std::invalid_argument("the output must differ from the input");
  if (exists(output) && !options.force) {
    throw std::invalid_argument(output + " exists; name another with -o or overwrite it with --force");
  }
  return as_bad_input_on_mcap_error([&] {
    const auto report = recording::recover(input, output);
    std::cout << "recovered " << report.messages << " messages in " << report.chunks << " chunks from "
              << input << " to " << output << "\n";
    for (const auto& range : report.dropped) {
      std::cout << "dropped bytes " << range.begin << ".." << range.end << " (" << (range.end - range.begin)
                << " bytes";
      if (range.chunks > 0) std::cout << ", " << range.chunks << " chunk" << (range.chunks == 1 ? "" : "s");
      if (range.messages > 0) std::cout << ", " << range.messages << " messages";
      std::cout << "): " << range.reason << "\n";
    }
    for (const auto& record : report.dropped_records) std::cout << "dropped " << record << "\n";
    if (report.bytes_dropped > 0 || report.messages_dropped > 0) {
      std::cout << "in all dropped " << report.bytes_dropped << " bytes and " << report.messages_dropped
                << " messages known to be lost\n";
    }
    if (report.rebuilt_last_indexes) std::cout << "rebuilt the message indexes of the last chunk\n";
    if (report.input_was_finished) std::cout << "the input was already complete; its summary was rebuilt\n";
    return kOk;
  });
}

}  // namespace

void add_bag_command(CLI::App& app, int& exit_code) {
  auto* bag = app.add_subcommand("bag", "look into MCAP recordings: info, export, check, recover, plot");
  bag->require_subcommand(1);

  auto info = std::make_shared<InfoOptions>();
  auto* info_cmd = bag->add_subcommand("info", "duration, topics, types, message counts and size");
  info_cmd->add_option("file", info->file, "the MCAP file")->required()->check(CLI::ExistingFile);
  info_cmd->add_flag("--json", info->json, "print JSON");
  info_cmd->callback([info, &exit_code] { exit_code = run_info(*info); });

  auto exp = std::make_shared<ExportOptions>();
  auto* export_cmd = bag->add_subcommand("export", "write one topic's messages as CSV");
  export_cmd->add_option("file", exp->file, "the MCAP file")->required()->check(CLI::ExistingFile);
  export_cmd->add_option("--topic", exp->topic, "the topic (full or short name)")->required();
  export_cmd->add_option("--csv", exp->csv, "the CSV file to write")->required();
  export_cmd->callback([exp, &exit_code] { exit_code = run_export(*exp); });

  auto check = std::make_shared<CheckOptions>();
  auto* check_cmd = bag->add_subcommand("check", "verify CRCs, indexes and statistics (exit 1 on a problem)");
  check_cmd->add_option("file", check->file, "the MCAP file")->required()->check(CLI::ExistingFile);
  check_cmd->callback([check, &exit_code] { exit_code = run_check(*check); });

  auto rec = std::make_shared<RecoverOptions>();
  auto* recover_cmd = bag->add_subcommand("recover", "rebuild a recording that was cut short");
  recover_cmd->add_option("file", rec->input, "the damaged file (FILE.part is found too)")->required();
  recover_cmd->add_option("-o,--output", rec->output, "where to write (default: FILE without .part)");
  recover_cmd->add_flag("--force", rec->force, "overwrite the output if it exists");
  recover_cmd->callback([rec, &exit_code] { exit_code = run_recover(*rec); });

  add_bag_plot_command(*bag, exit_code);
}

}  // namespace naoloop::cli
