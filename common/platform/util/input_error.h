// Errors by kind. A process exits by the kind of its error, not by which library threw it:
//
//   InputError   bad input the user gave: a file (missing, malformed, a field out of range), a flag,
//                a value. Exit code 2. The message names the source (file or flag) and the field.
//   anything else  the work failed (no convergence, a peer that never answered). Exit code 1.
//
// Loaders turn the errors of the libraries they use (yaml-cpp, OpenCV, std::stoi, map::at) into an
// InputError at the boundary where the file name is known, so no raw library message reaches a user.
#pragma once

#include <stdexcept>
#include <string>

namespace naoloop::util {

class InputError : public std::invalid_argument {
 public:
  // source: a file path or a flag ("--poses"); field: the key inside it ("" when the whole source is
  // at fault); problem: what is wrong, in words ("must be positive, got -3").
  InputError(std::string source, std::string field, const std::string& problem)
      : std::invalid_argument(format(source, field, problem)),
        source_(std::move(source)),
        field_(std::move(field)) {}

  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }

 private:
  static std::string format(const std::string& source, const std::string& field, const std::string& problem) {
    std::string text = source;
    if (!field.empty()) text += (text.empty() ? "" : ": ") + field;
    return text + (text.empty() ? "" : ": ") + problem;
  }

  std::string source_;
  std::string field_;
};

}  // namespace naoloop::util
