// URDF (common/platform/kinematics/robot_model.cpp): RobotModel::from_urdf_string on the raw text.
//
// And the guard of config::check_xml_text: any text it accepts, urdfdom's parser (TinyXML) must
// parse without reading past the terminating NUL. The text is parsed again from a copy that ends at
// an inaccessible page, so such an over-read faults on every run, not only when the heap after the
// string happens to hold something parseable (seed truncated-utf8-lead-byte.urdf).
#include <tinyxml.h>

#include "fuzz/fuzz_support.h"
#include "platform/config/xml_text.h"
#include "platform/kinematics/robot_model.h"
#include "support/guarded_c_string.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = naoloop::fuzz::as_text(data, size);
  naoloop::fuzz::refuse_or_accept(
      [&] { naoloop::kinematics::RobotModel::from_urdf_string(text, "fuzz.urdf"); });
  bool accepted = true;
  try {
    naoloop::config::check_xml_text(text, "fuzz.urdf");
  } catch (const std::exception&) {
    accepted = false;
  }
  if (accepted) {
    const naoloop::test::GuardedCString guarded(text);
    TiXmlDocument doc;
    doc.Parse(guarded.c_str());
  }
  return 0;
}
