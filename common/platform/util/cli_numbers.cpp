#include "platform/util/cli_numbers.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <vector>

namespace naoloop::util {
namespace {

constexpr const char* kFiniteCheck = "naoloop-finite-number";
constexpr const char* kIntegerCheck = "naoloop-integer-range";

enum class Kind { kOther, kFloat, kInt, kUint };

Kind kind_of(const std::string& type) {
  if (type == "FLOAT") return Kind::kFloat;
  if (type == "INT") return Kind::kInt;
  if (type == "UINT") return Kind::kUint;
  return Kind::kOther;
}

// The kinds of an option's value by its type name: "FLOAT" one element, "[TEXT,FLOAT]" a tuple's
// elements in order. Whatever follows the first ':' are the descriptions of its validators.
std::vector<Kind> element_kinds(const CLI::Option& option) {
  std::string type = option.get_type_name();
  type = type.substr(0, type.find(':'));
  if (type.size() < 2 || type.front() != '[' || type.back() != ']') return {kind_of(type)};
  std::vector<Kind> kinds;
  std::size_t begin = 1;
  while (begin < type.size()) {
    std::size_t end = type.find(',', begin);
    if (end == std::string::npos) end = type.size() - 1;
    kinds.push_back(kind_of(type.substr(begin, end - begin)));
    begin = end + 1;
  }
  return kinds;
}

bool has_check(CLI::Option& option, const std::string& name) {
  try {
    return option.get_validator(name)->get_name() == name;
  } catch (const CLI::OptionNotFound&) {
    return false;
  }
}

// In front of the option's own checks (a range check would otherwise speak first, and CLI::Range
// lets NaN through), for one element of a tuple or (index -1) for every value.
void add_check(CLI::Option& option, const char* name, int index, std::string (*problem)(const std::string&)) {
  CLI::Validator check([problem](std::string& value) { return problem(value); }, "", name);
  check.application_index(index);
  check.non_modifying();
  option.transform(check);
}

std::string signed_problem(const std::string& value) { return integer_problem(value, false); }
std::string unsigned_problem(const std::string& value) { return integer_problem(value, true); }

void visit(CLI::App& app, std::set<const CLI::Option*>& seen, NumberCheckCounts& counts) {
  for (CLI::Option* option : app.get_options()) {
    if (!seen.insert(option).second) continue;
    const std::vector<Kind> kinds = element_kinds(*option);
    const bool checked = has_check(*option, kFiniteCheck) || has_check(*option, kIntegerCheck);
    bool floating = false;
    bool integer = false;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      const int index = kinds.size() == 1 ? -1 : static_cast<int>(i);  // a tuple: by position
      if (kinds[i] == Kind::kFloat) {
        floating = true;
        if (!checked) add_check(*option, kFiniteCheck, index, finite_number_problem);
      } else if (kinds[i] == Kind::kInt || kinds[i] == Kind::kUint) {
        integer = true;
        if (!checked) {
          add_check(*option, kIntegerCheck, index,
                    kinds[i] == Kind::kUint ? unsigned_problem : signed_problem);
        }
      }
    }
    counts.floating += floating ? 1 : 0;
    counts.integer += integer ? 1 : 0;
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) visit(*sub, seen, counts);
}

// Parses the whole of `value` with strtoll/strtoull as CLI11 does (base 0: 10, 0x16, 010); false if
// any of it is left over (not a number: CLI11 says so itself).
template <typename T, typename Parse>
bool parse_whole(const std::string& value, Parse parse, T& out, bool& out_of_range) {
  if (value.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = parse(value.c_str(), &end, 0);
  out_of_range = errno == ERANGE;
  return end == value.c_str() + value.size();
}

}  // namespace

std::string finite_number_problem(const std::string& value) {
  if (value.empty()) return "";
  char* end = nullptr;
  const double number = std::strtod(value.c_str(), &end);
  if (end != value.c_str() + value.size()) return "";  // not a number: CLI11's own conversion says so
  return std::isfinite(number) ? "" : "must be a finite number, got " + value;
}

std::string integer_problem(const std::string& value, bool is_unsigned) {
  bool out_of_range = false;
  if (is_unsigned) {
    unsigned long long number = 0;
    if (!parse_whole(value, std::strtoull, number, out_of_range)) return "";
    const std::size_t first = value.find_first_not_of(" \t\n\v\f\r");  // strtoull skips these
    if (first != std::string::npos && value[first] == '-') {
      return "must be a non-negative integer, got " + value;
    }
    if (out_of_range) {
      return "must be an integer from 0 to " + std::to_string(std::numeric_limits<std::uint64_t>::max()) +
             ", got " + value;
    }
    return "";
  }
  long long number = 0;
  if (!parse_whole(value, std::strtoll, number, out_of_range)) return "";
  if (out_of_range) {
    return "must be an integer from " + std::to_string(std::numeric_limits<std::int64_t>::min()) + " to " +
           std::to_string(std::numeric_limits<std::int64_t>::max()) + ", got " + value;
  }
  return "";
}

NumberCheckCounts add_number_checks(CLI::App& app) {
  NumberCheckCounts counts;
  std::set<const CLI::Option*> seen;
  visit(app, seen, counts);
  return counts;
}

}  // namespace naoloop::util
