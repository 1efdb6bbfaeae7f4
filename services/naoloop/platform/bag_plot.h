// naoloop bag plot FILE --topic T --field PATH [--field PATH ...] [--robot ID] [--x stamp|index|cycle]
//                  --out F.png
// Any numeric field of any recorded topic against time (the message's stamp_ns, or its log time
// when it has none; seconds from the first plotted message), the message index (per robot), or
// the robot's cycle (the message's cycle or sequence_number: simulated time in lockstep), as a
// PNG (OpenCV): one panel, a legend entry per field (and per robot when the topic holds several
// and --robot does not choose one). Messages decode as everywhere in the project (dds::raw_to_json);
// fields are paths into that JSON view (field_path.h). Exit 2 naming the problem for an unknown
// topic, field, robot or a field that is not numeric.
#pragma once

#include <CLI/CLI.hpp>

namespace naoloop::cli {

// Adds `plot` to the `naoloop bag` subcommand.
void add_bag_plot_command(CLI::App& bag, int& exit_code);

}  // namespace naoloop::cli
