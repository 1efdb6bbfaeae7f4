// The check of XML text before any XML parser: why it exists (TinyXML's over-read), and what it
// refuses and accepts.
#include "platform/config/xml_text.h"

#include <gtest/gtest.h>
#include <tinyxml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "platform/util/input_error.h"

namespace naoloop::config {
namespace {

std::string refusal(std::string_view text) {
  try {
    check_xml_text(text, "t.xml");
  } catch (const util::InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The fault the check exists for, shown with bytes placed after the terminator instead of whatever
// the heap holds there: TinyXML 2.6.2 in UTF-8 mode steps over the whole sequence a lead byte
// announces, so it steps over the NUL of a text that ends inside one and parses the bytes beyond.
// (If a later TinyXML stops doing this, this test says so; the check stays harmless.)
TEST(XmlText, TinyXmlParsesBeyondTheTerminatorOfATextEndingInsideAUtf8Sequence) {
  const std::string text = "<?xml version=\"1.0\"?><robot name=\"r\"><link name=\"a\"/> \xE5";
  std::string memory = text;
  memory.push_back('\0');
  memory += "x<joint name=\"beyond_the_end\"/></robot>";

  TiXmlDocument doc;
  doc.Parse(memory.c_str());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  ASSERT_NE(robot, nullptr);
  const TiXmlElement* joint = robot->FirstChildElement("joint");
  ASSERT_NE(joint, nullptr) << "TinyXML no longer reads past the terminator";
  EXPECT_STREQ(joint->Attribute("name"), "beyond_the_end");

  EXPECT_TRUE(contains(refusal(text), "ends inside")) << refusal(text);
}

// The input that broke the fuzz run of a fresh machine: a URDF cut off after a space and a lone
// 0xE5, named by the offset of that byte.
TEST(XmlText, RefusesTheTruncatedUrdfFoundByTheFuzzerNamingTheByte) {
  const std::string text = read_file(std::filesystem::path(NAOLOOP_SOURCE_DIR) /
                                     "tests/fuzz/corpus/fuzz_urdf/truncated-utf8-lead-byte.urdf");
  ASSERT_EQ(text.size(), 2638u);
  const std::string why = refusal(text);
  EXPECT_TRUE(contains(why, "t.xml: not UTF-8 at byte 2637 (line 60)")) << why;
  EXPECT_TRUE(contains(why, "0xE5 starts a 3-byte UTF-8 sequence that the text ends inside")) << why;
}

TEST(XmlText, RefusesEveryKindOfNonUtf8ByteNamingItsOffset) {
  const std::pair<std::string, std::string> cases[] = {
      {"<a>\x80</a>", "byte 3 (line 1): byte 0x80 is a continuation byte without a lead byte"},
      {"<a>\xC0\xAF</a>", "0xC0 is a byte that never occurs in UTF-8"},
      {"<a>\xE0\x80\xAF</a>", "whose byte 2 is 0x80 (an overlong form"},
      {"<a>\xED\xA0\x80</a>", "0xED starts a 3-byte UTF-8 sequence whose byte 2 is 0xA0"},
      {"<a>\xF4\x90\x80\x80</a>", "0xF4 starts a 4-byte UTF-8 sequence whose byte 2 is 0x90"},
      {"<a>\xF5\x80\x80\x80</a>", "0xF5 is a byte that never occurs in UTF-8"},
      {"<a>\xC3\x28</a>", "whose byte 2 is 0x28 (not a continuation byte)"},
      {"<a>\xE2\x82</a>", "whose byte 3 is 0x3C (not a continuation byte)"},
      {"<a/>\n\xF0\x9F\x98",
       "byte 5 (line 2): byte 0xF0 starts a 4-byte UTF-8 sequence that the text ends inside"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_TRUE(contains(refusal(text), expected)) << refusal(text) << "\n expected: " << expected;
  }
}

TEST(XmlText, AcceptsMultiByteUtf8) {
  EXPECT_EQ(refusal("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<robot name=\"Gr\xC3\xB6\xC3\x9F"
                    "e \xE6\x97\xA5 \xF0\x9D\x84\x9E\"><!-- \xE2\x82\xAC --></robot>"),
            "");
}

TEST(XmlText, RefusesANulByteNamingItsOffset) {
  const std::string text("<a>b\0c</a>", 10);
  EXPECT_TRUE(contains(refusal(text), "a NUL byte at byte 4 (line 1)")) << refusal(text);
}

TEST(XmlText, RefusesTextThatIsNotWellFormed) {
  EXPECT_TRUE(contains(refusal("<a><b></a>"), "not well-formed XML (line 1): XML_ERROR_MISMATCHED_ELEMENT"))
      << refusal("<a><b></a>");
  EXPECT_TRUE(contains(refusal("<a>\n<b x=1/></a>"), "not well-formed XML (line 2)"))
      << refusal("<a>\n<b x=1/></a>");
  EXPECT_TRUE(contains(refusal(""), "not well-formed XML")) << refusal("");
}

TEST(XmlText, RefusesElementsNestedDeeperThanTheLimitBeforeARecursiveParserSeesThem) {
  const auto nested = [](int depth) {
    std::string text;
    for (int i = 0; i < depth; ++i) text += "<a>";
    for (int i = 0; i < depth; ++i) text += "</a>";
    return text;
  };
  EXPECT_EQ(refusal(nested(kMaxXmlElementDepth)), "");
  EXPECT_TRUE(contains(refusal(nested(kMaxXmlElementDepth + 1)), "elements nest deeper than 64 levels"))
      << refusal(nested(kMaxXmlElementDepth + 1));
  // Deeper than tinyxml2's own limit: refused by it, with the same words.
  EXPECT_TRUE(contains(refusal(nested(100000)), "elements nest deeper than 64 levels"))
      << refusal(nested(100000));
}

TEST(XmlText, RefusesDeclarationsTheParsersEndInDifferentPlaces) {
  // TinyXML ends an instruction at the first '>', tinyxml2 at "?>": the <b> between them would be an
  // element to one parser and nothing to the other.
  EXPECT_TRUE(
      contains(refusal("<?xml version=\"1.0\"?><?pi <b> ?><a/>"), "a processing instruction other than"))
      << refusal("<?xml version=\"1.0\"?><?pi <b> ?><a/>");
  EXPECT_NE(refusal("<a><?pi <b> ?></a>"), "");
  EXPECT_TRUE(
      contains(refusal("<?xml version=\"1.0\"?><?xml version=\"1.0\"?><a/>"), "processing instruction"));
  EXPECT_TRUE(contains(refusal("<?xml version=\">\"?><a/>"), "processing instruction"));
  EXPECT_TRUE(contains(refusal("<!DOCTYPE a [<!ELEMENT a ANY>]>\n<a/>"), "a document type or other <!...>"))
      << refusal("<!DOCTYPE a [<!ELEMENT a ANY>]>\n<a/>");
  EXPECT_EQ(refusal("<?xml version=\"1.0\"?>\n<!-- <b> --><a><![CDATA[<c>]]></a>"), "");
}

TEST(XmlText, RefusesTextLongerThanTheLimitBeforeReadingIt) {
  const std::string text(kMaxXmlTextBytes + 1, ' ');
  EXPECT_TRUE(contains(refusal(text), "more than the 16777216 allowed")) << refusal(text);
}

TEST(XmlText, AcceptsEveryShippedXmlFile) {
  int files = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(std::filesystem::path(NAOLOOP_SOURCE_DIR) / "config")) {
    const std::string extension = entry.path().extension().string();
    if (extension != ".xml" && extension != ".urdf") continue;
    ++files;
    EXPECT_EQ(refusal(read_file(entry.path())), "") << entry.path();
  }
  EXPECT_GE(files, 3);
}

}  // namespace
}  // namespace naoloop::config
