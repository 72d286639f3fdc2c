#include "reference/transfer_function.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "util/error.h"
#include "util/text_file.h"

namespace pvtc::reference {

// Defined in the generated transfer_presets.cpp (reference/CMakeLists.txt embeds data/tf/*.json).
struct EmbeddedPreset {
  const char* name;
  const char* json;
};
extern const EmbeddedPreset kEmbeddedPresets[];
extern const size_t kEmbeddedPresetCount;

namespace {

double unit_number(const nlohmann::json& v, const std::filesystem::path& source, const std::string& where, double lo,
                   double hi) {
  if (!v.is_number()) throw FileError(source, where + ": expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d) || d < lo || d > hi)
    throw FileError(source,
                    where + ": " + std::to_string(d) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  return d;
}

}  // namespace

TransferFunction parse_transfer_function(std::string_view json_text, const std::filesystem::path& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {  // out_of_range too: a number too large for a double
    throw FileError(source, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw FileError(source, "expected a JSON object with a \"points\" array");
  TransferFunction tf;
  if (j.contains("name")) {
    if (!j["name"].is_string()) throw FileError(source, "\"name\" must be a string");
    tf.name = j["name"].get<std::string>();
  } else {
    tf.name = source.stem().string();
  }
  if (j.contains("description")) {
    if (!j["description"].is_string()) throw FileError(source, "\"description\" must be a string");
    tf.description = j["description"].get<std::string>();
  }
  if (!j.contains("points") || !j["points"].is_array() || j["points"].empty())
    throw FileError(source, "\"points\" must be a non-empty array of control points");
  const auto& pts = j["points"];
  for (size_t i = 0; i < pts.size(); ++i) {
    const std::string where = "points[" + std::to_string(i) + "]";
    const auto& p = pts[i];
    if (!p.is_object()) throw FileError(source, where + ": expected an object {value, color, alpha}");
    for (const char* key : {"value", "color", "alpha"})
      if (!p.contains(key)) throw FileError(source, where + ": missing \"" + key + "\"");
    ControlPoint cp;
    cp.value = unit_number(p["value"], source, where + ".value", 0, 255);
    const auto& c = p["color"];
    if (!c.is_array() || c.size() != 3) throw FileError(source, where + ".color: expected [r, g, b] in 0..1");
    cp.r = unit_number(c[0], source, where + ".color[0]", 0, 1);
    cp.g = unit_number(c[1], source, where + ".color[1]", 0, 1);
    cp.b = unit_number(c[2], source, where + ".color[2]", 0, 1);
    cp.alpha = unit_number(p["alpha"], source, where + ".alpha", 0, 1);
    if (!tf.points.empty() && cp.value < tf.points.back().value)
      throw FileError(source, where + ".value: values must not decrease (" + std::to_string(cp.value) + " after " +
                                  std::to_string(tf.points.back().value) + ")");
    tf.points.push_back(cp);
  }
  return tf;
}

TransferFunction load_transfer_function(const std::filesystem::path& path) {
  return parse_transfer_function(read_text_file(path, "the transfer function file"), path);
}

std::vector<std::string> transfer_preset_names() {
  std::vector<std::string> names;
  for (size_t i = 0; i < kEmbeddedPresetCount; ++i) names.emplace_back(kEmbeddedPresets[i].name);
  std::sort(names.begin(), names.end());
  return names;
}

TransferFunction transfer_preset(std::string_view name) {
  for (size_t i = 0; i < kEmbeddedPresetCount; ++i)
    if (name == kEmbeddedPresets[i].name)
      return parse_transfer_function(kEmbeddedPresets[i].json, "preset " + std::string(name));
  std::string known;
  for (const auto& n : transfer_preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw UsageError("unknown transfer function preset '" + std::string(name) + "' (presets: " + known + ")");
}

TransferFunction resolve_transfer_function(const std::string& name_or_path) {
  for (size_t i = 0; i < kEmbeddedPresetCount; ++i)
    if (name_or_path == kEmbeddedPresets[i].name) return transfer_preset(name_or_path);
  if (!std::filesystem::exists(name_or_path)) {
    std::string known;
    for (const auto& n : transfer_preset_names()) known += (known.empty() ? "" : ", ") + n;
    throw UsageError("'" + name_or_path + "' is neither a transfer function preset (" + known + ") nor a file");
  }
  return load_transfer_function(name_or_path);
}

TransferTable tabulate(const TransferFunction& tf) {
  TransferTable table{};
  const auto& pts = tf.points;
  auto to8 = [](double x) { return uint8_t(std::lround(std::clamp(x, 0.0, 1.0) * 255.0)); };
  for (uint32_t v = 0; v < kTransferTableSize; ++v) {
    // The last point whose value is <= v, and the next one (equal values: the later point wins).
    size_t hi = 0;
    while (hi < pts.size() && pts[hi].value <= v) ++hi;
    ControlPoint c;
    if (hi == 0) {
      c = pts.front();
    } else if (hi == pts.size()) {
      c = pts.back();
    } else {
      const ControlPoint& a = pts[hi - 1];
      const ControlPoint& b = pts[hi];
      const double t = (v - a.value) / (b.value - a.value);  // b.value > v >= a.value
      c = {double(v), a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b),
           a.alpha + t * (b.alpha - a.alpha)};
    }
    table[v] = {to8(c.r), to8(c.g), to8(c.b), to8(c.alpha)};
  }
  return table;
}

}  // namespace pvtc::reference
