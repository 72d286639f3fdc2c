// The OS file cache for `--cache cold` (SPEC §10): drop a file's pages with posix_fadvise(DONTNEED) and
// measure, with mincore() on a read-only mapping, how much of it the kernel really keeps, so a report can
// say whether the advice was honoured (the kernel may keep pages that are mapped or dirty elsewhere).
#pragma once

#include <filesystem>

namespace pvtc::player {

// Fraction (0..1) of the file's pages resident in the page cache. Throws FileError if it cannot be read.
double resident_fraction(const std::filesystem::path& path);

struct CacheDrop {
  double resident_before = 0, resident_after = 0;
  bool honoured() const { return resident_after <= 0.01; }  // at most 1 % of the pages left
};

// Writes back dirty pages (fdatasync), then advises POSIX_FADV_DONTNEED for the whole file.
CacheDrop drop_file_cache(const std::filesystem::path& path);

}  // namespace pvtc::player
