// Numbered sequences: a directory of files in natural order, or a printf-style pattern
// ("step%03d.nrrd"); each file holds one step and all must have the same extent.
#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "io/readers.h"
#include "util/error.h"

namespace pvtc::io {

bool natural_less(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit((unsigned char)a[i]) && std::isdigit((unsigned char)b[j])) {
      size_t i_end = i, j_end = j;
      while (i_end < a.size() && std::isdigit((unsigned char)a[i_end])) ++i_end;
      while (j_end < b.size() && std::isdigit((unsigned char)b[j_end])) ++j_end;
      size_t i0 = i, j0 = j;  // skip leading zeros, then compare by length and digits
      while (i0 + 1 < i_end && a[i0] == '0') ++i0;
      while (j0 + 1 < j_end && b[j0] == '0') ++j0;
      if (i_end - i0 != j_end - j0) return i_end - i0 < j_end - j0;
      int c = a.compare(i0, i_end - i0, b, j0, j_end - j0);
      if (c != 0) return c < 0;
      if (i_end - i != j_end - j) return i_end - i < j_end - j;  // "01" after "1": deterministic
      i = i_end;
      j = j_end;
    } else {
      if (a[i] != b[j]) return (unsigned char)a[i] < (unsigned char)b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

namespace {

// One integer conversion "%d", "%5d" or "%05d" (also i, u) in a file name; "%%" is a literal percent.
struct Pattern {
  std::string prefix, suffix;
  int width = 0;
  bool zero_pad = false;

  // As printf would: the width counts a minus sign, zeros go after it.
  std::string format(int64_t index) const {
    std::string digits = std::to_string(index);
    if (int(digits.size()) < width)
      digits.insert(zero_pad && index < 0 ? 1 : 0, size_t(width) - digits.size(), zero_pad ? '0' : ' ');
    return prefix + digits + suffix;
  }
};

std::optional<Pattern> parse_pattern(const std::string& name) {
  Pattern p;
  std::string* part = &p.prefix;
  bool found = false;
  for (size_t i = 0; i < name.size(); ++i) {
    if (name[i] != '%') {
      *part += name[i];
      continue;
    }
    if (i + 1 < name.size() && name[i + 1] == '%') {
      *part += '%';
      ++i;
      continue;
    }
    if (found) return std::nullopt;  // two conversions
    size_t k = i + 1;
    if (k < name.size() && name[k] == '0') {
      p.zero_pad = true;
      ++k;
    }
    size_t digits_start = k;
    while (k < name.size() && std::isdigit((unsigned char)name[k])) ++k;
    if (k - digits_start > 3) return std::nullopt;
    if (k > digits_start) p.width = std::stoi(name.substr(digits_start, k - digits_start));
    if (k >= name.size() || (name[k] != 'd' && name[k] != 'i' && name[k] != 'u')) return std::nullopt;
    found = true;
    part = &p.suffix;
    i = k;
  }
  if (!found) return std::nullopt;
  return p;
}

bool is_file(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

}  // namespace

bool is_sequence_pattern(const std::filesystem::path& path) {
  return parse_pattern(path.filename().string()).has_value();
}

std::optional<std::string> format_pattern(const std::string& pattern, int64_t index) {
  auto p = parse_pattern(pattern);
  if (!p) return std::nullopt;
  return p->format(index);
}

std::vector<std::filesystem::path> sequence_files(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    for (const auto& entry : std::filesystem::directory_iterator(path, ec)) {
      std::string name = entry.path().filename().string();
      if (!name.empty() && name[0] != '.' && is_file(entry.path())) files.push_back(entry.path());
    }
    if (ec) throw FileError(path, "cannot list the directory: " + ec.message());
    std::sort(files.begin(), files.end(),
              [](const auto& a, const auto& b) { return natural_less(a.filename().string(), b.filename().string()); });
    if (files.empty()) throw FileError(path, "the directory holds no files to read as a sequence");
    return files;
  }
  auto pattern = parse_pattern(path.filename().string());
  if (!pattern) throw FileError(path, "no such file or directory");
  const std::filesystem::path dir = path.parent_path();
  unsigned first = is_file(dir / pattern->format(0)) ? 0 : 1;
  for (unsigned i = first; is_file(dir / pattern->format(i)); ++i) files.push_back(dir / pattern->format(i));
  if (files.empty())
    throw FileError(path, "no file matches the pattern (looked for " + (dir / pattern->format(0)).string() + " and " +
                              (dir / pattern->format(1)).string() + ")");
  return files;
}

}  // namespace pvtc::io
