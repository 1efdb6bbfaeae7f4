#include "platform/dds/field_path.h"

#include <cctype>

#include "platform/util/input_error.h"
#include "platform/util/integer_text.h"

namespace naoloop::dds {
namespace {

using json = nlohmann::ordered_json;

bool is_numeric(const json& node) { return node.is_number() || node.is_boolean(); }

// The text of a scalar as a match compares it: strings as they are, numbers as JSON prints them.
std::string scalar_text(const json& node) { return node.is_string() ? node.get<std::string>() : node.dump(); }

void collect(const json& node, const std::string& prefix, std::vector<std::string>& out) {
  if (is_numeric(node)) {
    out.push_back(prefix);
  } else if (node.is_object()) {
    for (const auto& [key, item] : node.items())
      collect(item, prefix.empty() ? key : prefix + "." + key, out);
  } else if (node.is_array()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      collect(node[i], prefix + "[" + std::to_string(i) + "]", out);
  }
}

}  // namespace

FieldPath::FieldPath(const std::string& text, const std::string& flag) : text_(text) {
  auto bad = [&](const std::string& why) {
    return util::InputError(flag, "", "field path '" + text + "': " + why);
  };
  if (text.empty()) throw bad("is empty");
  std::size_t i = 0;
  bool expect_segment = true;  // at the start and after '.'
  while (i < text.size()) {
    const char c = text[i];
    if (c == '.') {
      if (expect_segment) throw bad("an empty name at character " + std::to_string(i + 1));
      expect_segment = true;
      ++i;
    } else if (c == '[') {
      const std::size_t close = text.find(']', i);
      if (close == std::string::npos) throw bad("a '[' without its ']'");
      const std::string inside = text.substr(i + 1, close - i - 1);
      if (inside.empty()) throw bad("an empty '[]'");
      Step step;
      if (const auto eq = inside.find('='); eq != std::string::npos) {
        step.kind = Step::Kind::kMatch;
        step.name = inside.substr(0, eq);
        step.value = inside.substr(eq + 1);
        if (step.name.empty() || step.value.empty()) throw bad("'[" + inside + "]' needs [key=value]");
      } else {
        for (char d : inside) {
          if (!std::isdigit(static_cast<unsigned char>(d))) {
            throw bad("'[" + inside + "]' is neither an index nor key=value");
          }
        }
        const auto index = util::integer_from_text<std::size_t>(inside);
        if (!index) throw bad("the index '[" + inside + "]' is larger than any array");
        step.kind = Step::Kind::kIndex;
        step.index = *index;
      }
      steps_.push_back(step);
      expect_segment = false;
      i = close + 1;
    } else if (c == ']') {
      throw bad("a ']' without its '['");
    } else {
      if (!expect_segment) throw bad("a name right after ']' needs a '.' before it");
      std::size_t end = i;
      while (end < text.size() && text[end] != '.' && text[end] != '[' && text[end] != ']') ++end;
      Step step;
      step.kind = Step::Kind::kMember;
      step.name = text.substr(i, end - i);
      steps_.push_back(step);
      expect_segment = false;
      i = end;
    }
  }
  if (expect_segment) throw bad("ends with '.'");
}

const json* FieldPath::find_in(const json& message) const {
  const json* node = &message;
  for (const Step& step : steps_) {
    switch (step.kind) {
      case Step::Kind::kMember: {
        if (!node->is_object()) return nullptr;
        const auto it = node->find(step.name);
        if (it == node->end()) return nullptr;
        node = &*it;
        break;
      }
      case Step::Kind::kIndex: {
        if (node->is_array()) {
          if (step.index >= node->size()) return nullptr;
          node = &(*node)[step.index];
        } else if (node->is_object()) {
          if (step.index >= node->size()) return nullptr;
          auto it = node->begin();
          std::advance(it, static_cast<std::ptrdiff_t>(step.index));
          node = &*it;
        } else {
          return nullptr;
        }
        break;
      }
      case Step::Kind::kMatch: {
        const json* found = nullptr;
        if (node->is_array()) {
          for (const auto& item : *node) {
            if (!item.is_object()) continue;
            const auto key = item.find(step.name);
            if (key != item.end() && !key->is_structured() && scalar_text(*key) == step.value) {
              found = &item;
              break;
            }
          }
        } else if (node->is_object()) {
          const auto it = node->find(step.value);
          if (it != node->end()) found = &*it;
        }
        if (found == nullptr) return nullptr;
        node = found;
        break;
      }
    }
  }
  return node;
}

std::optional<double> FieldPath::number_in(const json& message) const {
  const json* node = find_in(message);
  if (node == nullptr || !is_numeric(*node)) return std::nullopt;
  if (node->is_boolean()) return node->get<bool>() ? 1.0 : 0.0;
  return node->get<double>();
}

std::vector<std::string> numeric_paths(const json& message) {
  std::vector<std::string> out;
  collect(message, "", out);
  return out;
}

}  // namespace naoloop::dds
