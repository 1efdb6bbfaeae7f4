// One check of every XML text before an XML parser sees it: robot models (URDF, parsed by urdfdom
// with TinyXML 2.6.2, and by tinyxml2 for the calibrated export) and Fast DDS XML profiles.
//
// Why it exists: TinyXML 2.6.2 trusts UTF-8 lead bytes. In UTF-8 mode (a declaration without an
// encoding, or with encoding="UTF-8") it steps over the whole sequence a lead byte announces, so a
// text that ends inside a sequence (a lone 0xE5 before the end) makes it step over the terminating
// NUL and go on parsing whatever the heap holds after the string: an over-read whose effect depends
// on what earlier inputs left in that memory (tests/platform/config/xml_text_test.cpp shows it with bytes
// placed after the terminator). A lone 0xEF near the end also stops its position tracking from
// advancing (a loop). On valid UTF-8 without NUL bytes neither can happen: every byte of a sequence
// is then non-zero.
//
// check_xml_text throws util::InputError(source, "", ...) naming the byte offset (and the line)
// when the text
//   - is longer than kMaxXmlTextBytes;
//   - holds a NUL byte (a parser given a C string silently stops there);
//   - is not UTF-8: a truncated, overlong or unexpected sequence, a surrogate, a code point above
//     U+10FFFF;
//   - is not well-formed XML (tinyxml2, given the length: it never reads past the text), or nests
//     elements deeper than kMaxXmlElementDepth (the parsers recurse once per level);
//   - holds a processing instruction other than the leading XML declaration, or a document type
//     or other `<!...>` declaration: the parsers disagree on where those end, so what one of them
//     skips the other could read as elements.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace naoloop::config {

inline constexpr std::size_t kMaxXmlTextBytes = 16u << 20;  // 16 MiB; the NAO's URDF is 30 kB
inline constexpr int kMaxXmlElementDepth = 64;              // a URDF nests 4 deep, a DDS profile 8

void check_xml_text(std::string_view text, const std::string& source);

// The text of the XML file at `path`, checked as above; InputError naming the file when it cannot
// be read or is longer than kMaxXmlTextBytes (found before reading it).
std::string read_xml_file(const std::string& path);

// The first byte offset at which `text` stops being UTF-8, and what is wrong there; npos when it
// is UTF-8 throughout. Exposed for the tests.
struct Utf8Problem {
  std::size_t offset = std::string_view::npos;
  std::string what;
};
Utf8Problem first_utf8_problem(std::string_view text);

}  // namespace naoloop::config
