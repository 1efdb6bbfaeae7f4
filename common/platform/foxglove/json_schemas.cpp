#include "platform/foxglove/json_schemas.h"

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace naoloop::foxglove {
namespace {

using nlohmann::ordered_json;

ordered_json object(std::initializer_list<std::pair<const char*, ordered_json>> properties) {
  ordered_json out = {{"type", "object"}, {"properties", ordered_json::object()}};
  for (const auto& [name, schema] : properties) out["properties"][name] = schema;
  return out;
}
ordered_json titled(const char* title, ordered_json schema) {
  ordered_json out = {{"title", title}};
  out.update(schema);
  return out;
}
ordered_json number() { return {{"type", "number"}}; }
ordered_json integer() { return {{"type", "integer"}}; }
ordered_json text() { return {{"type", "string"}}; }
ordered_json boolean() { return {{"type", "boolean"}}; }
ordered_json bytes() { return {{"type", "string"}, {"contentEncoding", "base64"}}; }
ordered_json array(ordered_json items) { return {{"type", "array"}, {"items", std::move(items)}}; }
ordered_json time() { return object({{"sec", integer()}, {"nsec", integer()}}); }
ordered_json color() { return object({{"r", number()}, {"g", number()}, {"b", number()}, {"a", number()}}); }
ordered_json point2() { return object({{"x", number()}, {"y", number()}}); }
ordered_json vector3() { return object({{"x", number()}, {"y", number()}, {"z", number()}}); }
ordered_json quaternion() {
  return object({{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}});
}
ordered_json pose() { return object({{"position", vector3()}, {"orientation", quaternion()}}); }

ordered_json scene_entity() {
  const ordered_json arrow = object({{"pose", pose()},
                                     {"shaft_length", number()},
                                     {"shaft_diameter", number()},
                                     {"head_length", number()},
                                     {"head_diameter", number()},
                                     {"color", color()}});
  const ordered_json sphere = object({{"pose", pose()}, {"size", vector3()}, {"color", color()}});
  const ordered_json line = object({{"type", integer()},
                                    {"pose", pose()},
                                    {"thickness", number()},
                                    {"scale_invariant", boolean()},
                                    {"points", array(vector3())},
                                    {"color", color()},
                                    {"colors", array(color())},
                                    {"indices", array(integer())}});
  const ordered_json label = object({{"pose", pose()},
                                     {"billboard", boolean()},
                                     {"font_size", number()},
                                     {"scale_invariant", boolean()},
                                     {"color", color()},
                                     {"text", text()}});
  return object({{"timestamp", time()},
                 {"frame_id", text()},
                 {"id", text()},
                 {"lifetime", time()},
                 {"frame_locked", boolean()},
                 {"metadata", array(object({{"key", text()}, {"value", text()}}))},
                 {"arrows", array(arrow)},
                 {"cubes", array(sphere)},
                 {"spheres", array(sphere)},
                 {"cylinders", array(object({}))},
                 {"lines", array(line)},
                 {"triangles", array(object({}))},
                 {"texts", array(label)},
                 {"models", array(object({}))}});
}

}  // namespace

std::string raw_image_schema() {
  return titled("foxglove.RawImage", object({{"timestamp", time()},
                                             {"frame_id", text()},
                                             {"width", integer()},
                                             {"height", integer()},
                                             {"encoding", text()},
                                             {"step", integer()},
                                             {"data", bytes()}}))
      .dump();
}

std::string compressed_image_schema() {
  return titled("foxglove.CompressedImage",
                object({{"timestamp", time()}, {"frame_id", text()}, {"data", bytes()}, {"format", text()}}))
      .dump();
}

std::string image_annotations_schema() {
  const ordered_json circle = object({{"timestamp", time()},
                                      {"position", point2()},
                                      {"diameter", number()},
                                      {"thickness", number()},
                                      {"fill_color", color()},
                                      {"outline_color", color()}});
  const ordered_json points = object({{"timestamp", time()},
                                      {"type", integer()},
                                      {"points", array(point2())},
                                      {"outline_color", color()},
                                      {"outline_colors", array(color())},
                                      {"fill_color", color()},
                                      {"thickness", number()}});
  const ordered_json label = object({{"timestamp", time()},
                                     {"position", point2()},
                                     {"text", text()},
                                     {"font_size", number()},
                                     {"text_color", color()},
                                     {"background_color", color()}});
  return titled("foxglove.ImageAnnotations",
                object({{"circles", array(circle)}, {"points", array(points)}, {"texts", array(label)}}))
      .dump();
}

std::string scene_update_schema() {
  const ordered_json deletion = object({{"timestamp", time()}, {"type", integer()}, {"id", text()}});
  return titled("foxglove.SceneUpdate",
                object({{"deletions", array(deletion)}, {"entities", array(scene_entity())}}))
      .dump();
}

std::string log_schema() {
  return titled("foxglove.Log", object({{"timestamp", time()},
                                        {"level", integer()},
                                        {"message", text()},
                                        {"name", text()},
                                        {"file", text()},
                                        {"line", integer()}}))
      .dump();
}

std::string calibration_progress_schema() {
  return titled("naoloop.CalibrationProgress", object({{"timestamp", time()},
                                                       {"robot_id", text()},
                                                       {"session_id", text()},
                                                       {"source", text()},
                                                       {"state", text()},
                                                       {"samples_done", integer()},
                                                       {"samples_total", integer()},
                                                       {"progress", number()},
                                                       {"message", text()}}))
      .dump();
}

std::string calibration_residuals_schema() {
  const ordered_json parameter =
      object({{"name", text()}, {"value_deg", number()}, {"stddev_deg", number()}});
  return titled("naoloop.CalibrationResiduals", object({{"timestamp", time()},
                                                        {"robot_id", text()},
                                                        {"session_id", text()},
                                                        {"version", integer()},
                                                        {"rms_reprojection_px", number()},
                                                        {"max_reprojection_px", number()},
                                                        {"samples", integer()},
                                                        {"accepted", boolean()},
                                                        {"verdict", text()},
                                                        {"parameters", array(parameter)}}))
      .dump();
}

}  // namespace naoloop::foxglove
