#include "platform/config/xml_text.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <utility>
#include <vector>

#include "platform/util/bounded_file.h"
#include "platform/util/input_error.h"

namespace naoloop::config {
namespace {

std::string hex_byte(unsigned char byte) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02X", byte);
  return text;
}

std::string where(std::string_view text, std::size_t offset) {
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
  return "byte " + std::to_string(offset) + " (line " + std::to_string(line) + ")";
}

// The number of bytes of the sequence `lead` starts, and the range of its second byte
// (RFC 3629, table 3-7 of the Unicode standard); 0 for a byte that cannot start a sequence.
struct LeadByte {
  int length = 0;
  unsigned char second_min = 0x80, second_max = 0xBF;
};

LeadByte lead_byte(unsigned char lead) {
  if (lead >= 0xC2 && lead <= 0xDF) return {2};
  if (lead == 0xE0) return {3, 0xA0, 0xBF};  // below: overlong
  if (lead == 0xED) return {3, 0x80, 0x9F};  // above: UTF-16 surrogates
  if (lead >= 0xE1 && lead <= 0xEF) return {3};
  if (lead == 0xF0) return {4, 0x90, 0xBF};  // below: overlong
  if (lead >= 0xF1 && lead <= 0xF3) return {4};
  if (lead == 0xF4) return {4, 0x80, 0x8F};  // above: beyond U+10FFFF
  return {};
}

void check_tree(const tinyxml2::XMLDocument& doc, const std::string& source) {
  std::vector<std::pair<const tinyxml2::XMLNode*, int>> open;  // node and its element depth
  for (const tinyxml2::XMLNode* child = doc.FirstChild(); child; child = child->NextSibling()) {
    open.emplace_back(child, 1);
  }
  std::reverse(open.begin(), open.end());
  while (!open.empty()) {
    const auto [node, depth] = open.back();
    open.pop_back();
    const int line = node->GetLineNum();
    const std::string at = " (line " + std::to_string(line) + ")";
    if (const auto* declaration = node->ToDeclaration()) {
      const std::string_view value = declaration->Value();
      if (node != doc.FirstChild() || value.find_first_of("<>") != std::string_view::npos) {
        throw util::InputError(source, "",
                               "a processing instruction other than the leading XML declaration" + at +
                                   " (not accepted: XML parsers disagree on where it ends)");
      }
    }
    if (node->ToUnknown()) {
      throw util::InputError(source, "",
                             "a document type or other <!...> declaration" + at +
                                 " (not accepted: XML parsers disagree on where it ends)");
    }
    if (node->ToElement() == nullptr) continue;
    if (depth > kMaxXmlElementDepth) {
      throw util::InputError(
          source, "", "elements nest deeper than " + std::to_string(kMaxXmlElementDepth) + " levels" + at);
    }
    const std::size_t first = open.size();
    for (const tinyxml2::XMLNode* child = node->FirstChild(); child; child = child->NextSibling()) {
      open.emplace_back(child, depth + 1);
    }
    std::reverse(open.begin() + static_cast<std::ptrdiff_t>(first), open.end());
  }
}

}  // namespace

Utf8Problem first_utf8_problem(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned char lead = byte(i);
    if (lead < 0x80) {
      ++i;
      continue;
    }
    const LeadByte expected = lead_byte(lead);
    if (expected.length == 0) {
      const char* why = lead < 0xC0 ? "a continuation byte without a lead byte"
                                    : "a byte that never occurs in UTF-8 (an overlong or out-of-range lead)";
      return {i, "byte " + hex_byte(lead) + " is " + why};
    }
    const auto sequence =
        "byte " + hex_byte(lead) + " starts a " + std::to_string(expected.length) + "-byte UTF-8 sequence";
    if (i + static_cast<std::size_t>(expected.length) > text.size()) {
      return {i, sequence + " that the text ends inside"};
    }
    for (int k = 1; k < expected.length; ++k) {
      const unsigned char next = byte(i + static_cast<std::size_t>(k));
      const unsigned char min = k == 1 ? expected.second_min : 0x80;
      const unsigned char max = k == 1 ? expected.second_max : 0xBF;
      if (next < min || next > max) {
        return {i, sequence + " whose byte " + std::to_string(k + 1) + " is " + hex_byte(next) +
                       (k == 1 && (next >= 0x80 && next <= 0xBF)
                            ? " (an overlong form, a surrogate or a code point above U+10FFFF)"
                            : " (not a continuation byte)")};
      }
    }
    i += static_cast<std::size_t>(expected.length);
  }
  return {};
}

void check_xml_text(std::string_view text, const std::string& source) {
  if (text.size() > kMaxXmlTextBytes) {
    throw util::InputError(source, "",
                           "the XML text has " + std::to_string(text.size()) + " bytes, more than the " +
                               std::to_string(kMaxXmlTextBytes) + " allowed (kMaxXmlTextBytes)");
  }
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    throw util::InputError(source, "", "a NUL byte at " + where(text, nul) + " (XML text holds none)");
  }
  if (const Utf8Problem problem = first_utf8_problem(text); problem.offset != std::string_view::npos) {
    throw util::InputError(source, "", "not UTF-8 at " + where(text, problem.offset) + ": " + problem.what);
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    const std::string why =
        doc.ErrorID() == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED
            ? "elements nest deeper than " + std::to_string(kMaxXmlElementDepth) + " levels"
            : std::string(doc.ErrorName());
    throw util::InputError(source, "",
                           "not well-formed XML (line " + std::to_string(doc.ErrorLineNum()) + "): " + why);
  }
  check_tree(doc, source);
}

std::string read_xml_file(const std::string& path) {
  std::string text = util::read_bounded_file(path, kMaxXmlTextBytes, "XML", "kMaxXmlTextBytes");
  check_xml_text(text, path);
  return text;
}

}  // namespace naoloop::config
