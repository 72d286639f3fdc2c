#include "conform/suite.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "reference/driver_model.h"
#include "reference/transfer_function.h"
#include "util/error.h"
#include "util/text_file.h"

namespace pvtc::conform {
namespace {

using json = nlohmann::json;

// Reads the fields of one case (the suite's defaults merged under it), naming case and field in errors.
class Fields {
 public:
  Fields(const json& j, std::filesystem::path source, std::string where)
      : j_(j), source_(std::move(source)), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw FileError(source_, where_ + ": \"" + field + "\": " + problem);
  }
  bool has(const char* k) const { return j_.contains(k); }
  const std::filesystem::path& source() const { return source_; }
  template <class T>
  void get(const char* k, T& out) const {
    if (!has(k)) return;
    check_integers<T>(k, j_.at(k));
    try {
      out = j_.at(k).get<T>();
    } catch (const json::exception& e) {
      fail(k, std::string("wrong type (") + e.what() + ")");
    }
  }
  template <class T, class Parse>
  void parse(const char* k, T& out, Parse p, const char* choices) const {
    if (!has(k)) return;
    std::string s;
    get(k, s);
    const auto v = p(s);
    if (!v) fail(k, "'" + s + "' is not one of " + choices);
    out = *v;
  }

 private:
  // nlohmann converts any number to an integer field with a plain cast: 1e76 into a uint32_t is undefined
  // behaviour, and -1 or 2^32 + 1 silently wrap (found by fuzz/suite_fuzz). Integer fields (and lists of
  // them) take integers in range only.
  template <class T>
  void check_integers(const char* k, const json& v) const {
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      using limits = std::numeric_limits<T>;
      const bool ok = v.is_number_integer() &&
                      (v.is_number_unsigned() ? v.get<uint64_t>() <= uint64_t(limits::max())
                                              : std::is_signed_v<T> && v.get<int64_t>() >= int64_t(limits::min()));
      if (!ok) fail(k, "must be an integer in " + std::to_string(limits::min()) + ".." + std::to_string(limits::max()));
    } else if constexpr (requires { typename T::value_type; } && !std::is_same_v<T, std::string>) {
      if (v.is_array())
        for (const json& e : v) check_integers<typename T::value_type>(k, e);
    }
  }

  const json& j_;
  std::filesystem::path source_;
  std::string where_;
};

std::optional<Expectation> parse_expectation(std::string_view s) {
  if (s == "exact") return Expectation::Exact;
  if (s == "bounds") return Expectation::Bounds;
  return std::nullopt;
}

FrameCase parse_frame(const Fields& f) {
  FrameCase c;
  f.get("dataset", c.dataset);
  f.get("data", c.data);
  if (f.has("data") && c.data.empty()) f.fail("data", "must name a file");
  if (!c.data.empty() && std::filesystem::path(c.data).is_relative())
    c.data = (f.source().parent_path() / c.data).string();  // beside the suite file, as "tf" files
  if (f.has("size")) {
    std::vector<uint32_t> s;
    f.get("size", s);
    if (s.size() != 3 || !s[0] || !s[1] || !s[2]) f.fail("size", "must be [X, Y, Z], each at least 1");
    c.size = {s[0], s[1], s[2]};
  }
  f.get("steps", c.steps);
  f.get("seed", c.seed);
  if (c.steps == 0) f.fail("steps", "must be at least 1");
  f.get("render_steps", c.render_steps);
  if (c.render_steps.empty()) f.fail("render_steps", "must list at least one step");
  for (uint32_t t : c.render_steps)  // a data file's step count is known when it is read (the runner checks)
    if (t >= c.steps && c.data.empty())
      f.fail("render_steps", "step " + std::to_string(t) + " >= steps " + std::to_string(c.steps));
  f.parse("format", c.format, parse_format, "raw, pvtc, epvtc or astc-WxH[xD]-rgb|rgba (pvtc formats)");
  f.parse("quality", c.quality, parse_quality, "fast, high, max");
  f.parse("encode_profile", c.encode_profile, parse_profile, profile_names().c_str());
  f.parse("reference_profile", c.reference_profile, parse_profile, profile_names().c_str());
  f.parse("ccc", c.ccc, parse_ccc, "exact, thesis");
  if (f.has("rotate")) {
    std::vector<double> r;
    f.get("rotate", r);
    if (r.size() != 3) f.fail("rotate", "must be [X, Y, Z] degrees");
    c.rotate = {r[0], r[1], r[2]};
  }
  f.get("scale", c.scale);
  f.get("slices", c.slices);
  if (f.has("image")) {
    std::vector<uint32_t> s;
    f.get("image", s);
    if (s.size() != 2 || !s[0] || !s[1]) f.fail("image", "must be [WIDTH, HEIGHT], each at least 1");
    c.width = s[0], c.height = s[1];
  }
  if (f.has("region")) {
    std::vector<uint32_t> r;
    f.get("region", r);
    if (r.size() != 4 || !r[2] || !r[3] || uint64_t(r[0]) + r[2] > c.width || uint64_t(r[1]) + r[3] > c.height)
      f.fail("region", "must be [X, Y, WIDTH, HEIGHT] inside the image (rows from the top)");
    c.region = {r[0], r[1], r[2], r[3]};
  }
  f.get("tf", c.tf);
  // A transfer-function file named relative to the suite file (not to the working directory), so a suite
  // runs from anywhere; a preset name or an absolute path stays as it is.
  if (const auto names = reference::transfer_preset_names();
      std::find(names.begin(), names.end(), c.tf) == names.end() && std::filesystem::path(c.tf).is_relative()) {
    const auto beside = f.source().parent_path() / c.tf;
    if (std::filesystem::exists(beside)) c.tf = beside.string();
  }
  f.parse("framebuffer", c.framebuffer, reference::parse_framebuffer_format, "rgba8, rgba16f, rgba32f");
  f.parse("layers", c.layers, reference::parse_layer_interpolation, "fixed8, float");
  f.parse("expect", c.expect, parse_expectation, "exact, bounds");
  f.get("tolerance_lsb", c.tolerance_lsb);
  if (!(c.tolerance_lsb >= 0)) f.fail("tolerance_lsb", "must be >= 0");
  return c;
}

// One case before parsing: its name, its own fields (merged over the defaults later) and where it came from.
struct RawCase {
  std::string name;
  json fields;
  std::string origin;  // "" for "cases", else "matrix 'M'"
};

// A name fragment: letters, digits and . _ + - only, so that names stay readable, shell-safe and free of
// the glob characters of --filter ('/' joins the fragments).
bool valid_fragment(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](unsigned char ch) {
    return std::isalnum(ch) || ch == '.' || ch == '_' || ch == '+' || ch == '-';
  });
}

// One matrix's errors: FileError naming the matrix and the field.
class MatrixErrors {
 public:
  MatrixErrors(const std::filesystem::path& source, const std::string& name)
      : source_(source), where_("matrix '" + name + "'") {}
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw FileError(source_, where_ + ": \"" + field + "\": " + problem);
  }
  const std::string& where() const { return where_; }

 private:
  const std::filesystem::path& source_;
  std::string where_;
};

// Each axis of a matrix: a list of entries, an entry an object with a "name" fragment and case fields.
struct Axis {
  std::string label;  // for errors: the axis's name or its position
  const json* entries;
};

// The matrix's own fields: its name (returned), the known keys, "description", "base" and "axes" present.
std::string check_matrix(const json& m, size_t index, const std::filesystem::path& source) {
  if (!m.is_object() || !m.contains("name") || !m["name"].is_string() || m["name"].get<std::string>().empty())
    throw FileError(source, "matrix " + std::to_string(index) + " needs a non-empty \"name\" string");
  const std::string mname = m["name"].get<std::string>();
  const MatrixErrors err(source, mname);
  if (!valid_fragment(mname)) err.fail("name", "use letters, digits and . _ + - only");
  for (const auto& [k, v] : m.items())
    if (k != "name" && k != "description" && k != "base" && k != "axes" && k != "exclude")
      err.fail(k, "not a matrix field (name, description, base, axes, exclude)");
  if (m.contains("description") && !m["description"].is_string()) err.fail("description", "must be a string");
  const json base = m.value("base", json::object());
  if (!base.is_object()) err.fail("base", "must be an object of case fields");
  if (base.contains("name")) err.fail("base", "cannot set \"name\" (the axes name the cases)");
  if (!m.contains("axes") || !m["axes"].is_array() || m["axes"].empty())
    err.fail("axes", "must be a non-empty array of axes (arrays of entries, or names of the suite's \"axes\")");
  return mname;
}

// The matrix's axes, inline or named in the suite's "axes", their entries checked; capped in product.
std::vector<Axis> matrix_axes(const json& m, const json& named_axes, const MatrixErrors& err) {
  std::vector<Axis> axes;
  for (size_t a = 0; a < m["axes"].size(); ++a) {
    const json& ax = m["axes"][a];
    Axis axis{"axis " + std::to_string(a), &ax};
    if (ax.is_string()) {
      const std::string n = ax.get<std::string>();
      if (!named_axes.contains(n)) err.fail("axes", "axis '" + n + "' is not in the suite's \"axes\"");
      axis = {"axis '" + n + "'", &named_axes[n]};
    }
    const json& entries = *axis.entries;
    if (!entries.is_array() || entries.empty()) err.fail("axes", axis.label + " must be a non-empty array of entries");
    std::set<std::string> fragments;
    for (size_t e = 0; e < entries.size(); ++e) {
      const json& en = entries[e];
      const std::string at = axis.label + " entry " + std::to_string(e);
      if (!en.is_object() || !en.contains("name") || !en["name"].is_string())
        err.fail("axes", at + " needs a \"name\" string (its part of the case names; may be empty)");
      const std::string frag = en["name"].get<std::string>();
      if (!valid_fragment(frag)) err.fail("axes", at + " '" + frag + "': use letters, digits and . _ + - only");
      if (!fragments.insert(frag).second)
        err.fail("axes", at + ": the name '" + frag + "' appears twice in " + axis.label);
      if (en.contains("description") && !en["description"].is_string())
        err.fail("axes", at + ": \"description\" must be a string");
    }
    axes.push_back(axis);
  }
  // A product explodes quickly (and suite files are untrusted input, fuzz/suite_fuzz): cap the expansion.
  constexpr size_t kMaxCases = 100000;
  size_t product = 1;
  for (const Axis& axis : axes)
    if ((product *= axis.entries->size()) > kMaxCases)
      err.fail("axes", "expands to more than " + std::to_string(kMaxCases) + " cases");
  return axes;
}

// The matrix's "exclude" entries, checked.
json matrix_excludes(const json& m, const MatrixErrors& err) {
  const json exclude = m.value("exclude", json::array());
  if (!exclude.is_array()) err.fail("exclude", "must be an array of {fields..., \"reason\"}");
  for (const json& x : exclude) {
    if (!x.is_object() || !x.contains("reason") || !x["reason"].is_string() || x["reason"].get<std::string>().empty())
      err.fail("exclude", "every entry needs a \"reason\" string (say why the combination is not run)");
    if (x.size() < 2) err.fail("exclude", "an entry names at least one field (or \"match\", a glob on the case name)");
    if (x.contains("match") && !x["match"].is_string()) err.fail("exclude", "\"match\" must be a glob string");
  }
  return exclude;
}

// The case of one combination (entry at[a] of axis a): its name, and the matrix's base with the entries'
// fields over it, each field set by one axis at most.
RawCase combination(const json& m, const std::string& mname, const std::vector<Axis>& axes,
                    const std::vector<size_t>& at, const MatrixErrors& err) {
  json fields = m.value("base", json::object());
  std::map<std::string, std::string> set_by;  // field -> the axis entry that set it
  std::string name = mname, description;
  bool first = true;
  for (size_t a = 0; a < axes.size(); ++a) {
    const json& en = (*axes[a].entries)[at[a]];
    const std::string frag = en["name"].get<std::string>();
    if (!frag.empty()) name += (first ? "-" : "/") + frag, first = false;
    if (en.contains("description"))
      description += (description.empty() ? "" : "; ") + en["description"].get<std::string>();
    for (const auto& [k, v] : en.items()) {
      if (k == "name" || k == "description") continue;
      const std::string who = axes[a].label + " entry '" + frag + "'";
      if (const auto it = set_by.find(k); it != set_by.end())
        err.fail(k, "set by " + it->second + " and by " + who + " (one axis per field)");
      set_by.emplace(k, who);
      fields[k] = v;
    }
  }
  if (description.empty()) description = m.value("description", "");
  fields["description"] = description;
  return {name, std::move(fields), err.where()};
}

// The first "exclude" entry that matches case `name` with `merged` fields (the defaults under its own), or
// null.
const json* excluded_by(const json& exclude, const std::string& name, const json& merged) {
  for (const json& x : exclude) {
    bool hit = !x.contains("match") || matches(x["match"].get<std::string>(), name);
    for (const auto& [k, v] : x.items())
      if (k != "reason" && k != "match") hit = hit && merged.contains(k) && merged[k] == v;
    if (hit) return &x;
  }
  return nullptr;
}

// Expands matrix `m` (docs/conformance.md, "Case matrices") by cartesian product of its axes, the first
// axis varying slowest; a case is named NAME-FRAG1/FRAG2/... from its entries' non-empty "name"s.
void expand_matrix(const json& m, size_t index, const json& named_axes, const json& defaults,
                   const std::filesystem::path& source, std::vector<RawCase>& out,
                   std::vector<ExcludedCase>& excluded) {
  const std::string mname = check_matrix(m, index, source);
  const MatrixErrors err(source, mname);
  const std::vector<Axis> axes = matrix_axes(m, named_axes, err);
  const json exclude = matrix_excludes(m, err);
  std::vector<size_t> at(axes.size(), 0);
  for (;;) {
    RawCase rc = combination(m, mname, axes, at, err);
    json merged = defaults;
    merged.update(rc.fields);
    if (const json* why = excluded_by(exclude, rc.name, merged))
      excluded.push_back({rc.name, (*why)["reason"].get<std::string>()});
    else
      out.push_back(std::move(rc));
    // Next combination: the last axis varies fastest.
    size_t a = axes.size();
    while (a > 0 && ++at[a - 1] == axes[a - 1].entries->size()) at[--a] = 0;
    if (a == 0) break;
  }
}

}  // namespace

std::string_view to_string(Expectation e) { return e == Expectation::Exact ? "exact" : "bounds"; }

Suite parse_suite(std::string_view text, const std::filesystem::path& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw FileError(source, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || (!j.contains("cases") && !j.contains("matrix")) ||
      (j.contains("cases") && !j["cases"].is_array()) || (j.contains("matrix") && !j["matrix"].is_array()))
    throw FileError(source, "a suite is an object with a \"cases\" array, a \"matrix\" array or both");
  Suite s;
  s.source = source;
  // json::value() throws type_error for a field of another type (found by fuzz/suite_fuzz).
  for (const char* k : {"name", "description"})
    if (j.contains(k) && !j[k].is_string()) throw FileError(source, "\"" + std::string(k) + "\" must be a string");
  s.name = j.value("name", source.stem().string());
  s.description = j.value("description", "");
  const json defaults = j.value("defaults", json::object());
  if (!defaults.is_object()) throw FileError(source, "\"defaults\" must be an object");
  const json named_axes = j.value("axes", json::object());
  if (!named_axes.is_object()) throw FileError(source, "\"axes\" must be an object of named axes");

  std::vector<RawCase> raw;
  const json cases = j.value("cases", json::array());
  for (size_t i = 0; i < cases.size(); ++i) {
    const json& cj = cases[i];
    if (!cj.is_object() || !cj.contains("name") || !cj["name"].is_string())
      throw FileError(source, "case " + std::to_string(i) + " needs a \"name\" string");
    raw.push_back({cj["name"].get<std::string>(), cj, ""});
  }
  const json matrices = j.value("matrix", json::array());
  for (size_t i = 0; i < matrices.size(); ++i)
    expand_matrix(matrices[i], i, named_axes, defaults, source, raw, s.excluded);

  std::set<std::string> names;
  for (const ExcludedCase& x : s.excluded) names.insert(x.name);
  for (const RawCase& rc : raw) {
    Case c;
    c.name = rc.name;
    if (!names.insert(c.name).second)
      throw FileError(source,
                      "case name '" + c.name + "' appears twice" + (rc.origin.empty() ? "" : " (" + rc.origin + ")"));
    json merged = defaults;
    merged.update(rc.fields);
    const Fields f(merged, source, "case '" + c.name + "'" + (rc.origin.empty() ? "" : " (" + rc.origin + ")"));
    f.get("description", c.description);
    f.get("models", c.models);
    for (const std::string& m : c.models)
      if (!reference::find_driver_model(m))
        f.fail("models", "'" + m + "' is not a driver model (" + reference::driver_model_names() + ")");
    std::string type = "frame";
    f.get("type", type);
    if (type == "probe") {
      c.kind = Case::Kind::Probe;
      f.get("probe", c.probe.probe);
      if (c.probe.probe.empty()) f.fail("probe", "a probe case names its probe (pvtc probe --help)");
      f.get("samples", c.probe.samples);
      f.get("seed", c.probe.seed);
    } else if (type == "frame") {
      c.kind = Case::Kind::Frame;
      c.frame = parse_frame(f);
    } else {
      f.fail("type", "'" + type + "' is not one of probe, frame");
    }
    s.cases.push_back(std::move(c));
  }
  return s;
}

Suite load_suite(const std::filesystem::path& path) {
  return parse_suite(read_text_file(path, "the suite file"), path);
}

std::filesystem::path default_suite_dir() {
  if (const char* d = std::getenv("PVTC_SUITE_DIR"); d && *d) return d;
  // A build tree finds the source tree's suites; an installed tool, the copy installed beside it
  // (PREFIX/bin/pvtc -> PREFIX/share/pvtc/suites).
  if (std::filesystem::is_directory(PVTC_SUITE_DIR)) return PVTC_SUITE_DIR;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / "share" / "pvtc" / "suites";
    if (std::filesystem::is_directory(installed)) return installed;
  }
  return PVTC_SUITE_DIR;
}

Suite resolve_suite(const std::string& name_or_path, const std::filesystem::path& suite_dir) {
  const std::filesystem::path named = suite_dir / (name_or_path + ".json");
  if (name_or_path.find('/') == std::string::npos && name_or_path.find('.') == std::string::npos) {
    if (!std::filesystem::exists(named))
      throw UsageError("no suite named '" + name_or_path + "' in " + suite_dir.string());
    return load_suite(named);
  }
  return load_suite(name_or_path);
}

bool runs_under(const Case& c, std::string_view model) {
  return c.models.empty() || std::find(c.models.begin(), c.models.end(), model) != c.models.end();
}

std::string Shard::to_string() const { return std::to_string(index) + "/" + std::to_string(count); }

Shard parse_shard(std::string_view text) {
  const auto bad = [&] {
    return UsageError("--shard: '" + std::string(text) + "' is not K/N with 1 <= K <= N (e.g. 2/4)");
  };
  const size_t slash = text.find('/');
  if (slash == std::string_view::npos) throw bad();
  const auto number = [&](std::string_view d) {
    if (d.empty() || d.size() > 9 || !std::all_of(d.begin(), d.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
      throw bad();
    return uint32_t(std::stoul(std::string(d)));
  };
  Shard sh{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (sh.index < 1 || sh.index > sh.count) throw bad();
  return sh;
}

bool in_shard(const Shard& shard, std::string_view case_name) {
  uint64_t h = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (unsigned char ch : case_name) h = (h ^ ch) * 1099511628211ull;
  // FNV's low bits mix poorly (bit 0 is the parity of the characters' bit 0): MurmurHash3's finaliser.
  h = (h ^ (h >> 33)) * 0xff51afd7ed558ccdull;
  h = (h ^ (h >> 33)) * 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h % shard.count == shard.index - 1;
}

bool matches(std::string_view pattern, std::string_view name) {
  if (pattern.empty()) return true;
  // Iterative glob match with backtracking to the last '*'.
  size_t p = 0, n = 0, star = std::string_view::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
      ++p, ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++, mark = n;
    } else if (star != std::string_view::npos) {
      p = star + 1, n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

}  // namespace pvtc::conform
