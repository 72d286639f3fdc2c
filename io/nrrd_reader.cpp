// NRRD input through teem: 3D files (one step) and 4D files (time = the 4th, slowest axis), attached or
// detached data, any encoding teem reads. The header is read and validated first (sizes, type, and for
// attached raw data the file's length), then teem reads the data and its result is checked again.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <bzlib.h>

#include "io/readers.h"
#include "io/teem_support.h"
#include "io/voxel_convert.h"
#include "util/checked.h"
#include "util/error.h"

namespace pvtc::io {

namespace {

std::optional<VoxelType> voxel_type(int nrrd_type) {
  switch (nrrd_type) {
    case nrrdTypeUChar:
      return VoxelType::U8;
    case nrrdTypeShort:
      return VoxelType::I16;
    case nrrdTypeUShort:
      return VoxelType::U16;
    case nrrdTypeFloat:
      return VoxelType::F32;
    case nrrdTypeDouble:
      return VoxelType::F64;
    default:
      return std::nullopt;
  }
}

// Checks what the header alone says; returns the voxels of one step and the number of steps.
std::pair<Extent3, uint32_t> check_header(const std::filesystem::path& path, const Nrrd* n) {
  if (!voxel_type(n->type))
    throw FileError(path, std::string("NRRD type '") + airEnumStr(nrrdType, n->type) +
                              "' is not supported (uint8, int16, uint16, float, double are)");
  if (n->dim != 3 && n->dim != 4)
    throw FileError(
        path, "a 3D or 4D NRRD is needed (x, y, z[, time]); this one has " + std::to_string(n->dim) + " dimensions");
  for (unsigned ax = 0; ax < n->dim; ++ax) {
    if (n->axis[ax].size == 0 || n->axis[ax].size > std::numeric_limits<uint32_t>::max())
      throw FileError(path,
                      "axis " + std::to_string(ax) + " has the unusable size " + std::to_string(n->axis[ax].size));
    int kind = n->axis[ax].kind;
    if (ax < 3 && kind != nrrdKindUnknown && !nrrdKindIsDomain(kind))
      throw FileError(path, "axis " + std::to_string(ax) + " is of kind '" + airEnumStr(nrrdKind, kind) +
                                "', not a spatial axis (only scalar volumes are supported)");
  }
  Extent3 e{uint32_t(n->axis[0].size), uint32_t(n->axis[1].size), uint32_t(n->axis[2].size)};
  uint32_t steps = n->dim == 4 ? uint32_t(n->axis[3].size) : 1;
  check_step_count(path, steps);
  if (!checked_product(e.x, e.y, e.z, steps, nrrdTypeSize[n->type]))
    throw FileError(path, "the sizes in the header overflow: " + e.to_string() + " x " + std::to_string(steps));
  return {e, steps};
}

double axis_spacing(const Nrrd* n, unsigned ax) {
  double sp = AIR_NAN;
  double vec[NRRD_SPACE_DIM_MAX];
  int status = nrrdSpacingCalculate(n, ax, &sp, vec);
  bool known = status == nrrdSpacingStatusScalarNoSpace || status == nrrdSpacingStatusScalarWithSpace ||
               status == nrrdSpacingStatusDirection;
  return known && std::isfinite(sp) && sp > 0 ? sp : 1.0;
}

std::string key_value(const Nrrd* n, const char* key) {
  char* text = nrrdKeyValueGet(n, key);
  std::string s = text ? text : "";
  std::free(text);
  return s;
}

// The type the data had before it was written (save_nrrd records it); nullopt when absent.
std::optional<VoxelType> recorded_source_type(const std::filesystem::path& path, const Nrrd* n) {
  std::string s = key_value(n, kKeySourceType);
  if (s.empty()) return std::nullopt;
  for (VoxelType t : {VoxelType::U8, VoxelType::I16, VoxelType::U16, VoxelType::F32, VoxelType::F64})
    if (s == to_string(t)) return t;
  throw FileError(path, std::string("unknown ") + kKeySourceType + " '" + s + "'");
}

// The range of the 8-bit codes of a file written by save_nrrd(Animation); nullopt when absent.
std::optional<ValueRange> recorded_range(const std::filesystem::path& path, const Nrrd* n) {
  std::string lo_s = key_value(n, kKeyRangeMin), hi_s = key_value(n, kKeyRangeMax);
  if (lo_s.empty() && hi_s.empty()) return std::nullopt;
  char* end_lo = nullptr;
  char* end_hi = nullptr;
  ValueRange r;
  r.min = std::strtod(lo_s.c_str(), &end_lo);
  r.max = std::strtod(hi_s.c_str(), &end_hi);
  bool ok = !lo_s.empty() && *end_lo == '\0' && !hi_s.empty() && *end_hi == '\0' && std::isfinite(r.min) &&
            std::isfinite(r.max) && r.min <= r.max;
  if (!ok)
    throw FileError(path, "the recorded range '" + lo_s + "'..'" + hi_s + "' (" + kKeyRangeMin + ", " + kKeyRangeMax +
                              ") is not a valid pair of numbers");
  r.source_type = recorded_source_type(path, n).value_or(VoxelType::U8);
  return r;
}

// Where a NRRD's data are: the rest of the file after the header (attached), or each detached data file
// from its start (named in the header, as a list, or by a printf format and a range of indices).
struct DataSegment {
  std::filesystem::path file;
  uint64_t start = 0, bytes = 0;
};

std::vector<DataSegment> data_segments(const std::filesystem::path& path, std::FILE* header, const NrrdIoState* nio) {
  std::vector<DataSegment> out;
  auto add = [&](const std::filesystem::path& file, uint64_t start) {
    std::error_code ec;
    const uint64_t size = std::filesystem::file_size(file, ec);
    if (ec) throw FileError(path, "cannot read the data file " + file.string() + ": " + ec.message());
    out.push_back({file, start, size > start ? size - start : 0});
  };
  const std::filesystem::path dir = path.parent_path();
  auto resolve = [&](const std::string& name) {
    std::filesystem::path p(name);
    return p.is_absolute() ? p : dir / p;
  };
  if (nio->dataFNFormat) {
    const int step = nio->dataFNStep;
    if (step == 0 || (step > 0) != (nio->dataFNMax >= nio->dataFNMin))
      throw FileError(path, "the data file range does not step from its first index to its last");
    for (int64_t i = nio->dataFNMin; step > 0 ? i <= nio->dataFNMax : i >= nio->dataFNMax; i += step) {
      const auto name = format_pattern(nio->dataFNFormat, i);
      if (!name)
        throw FileError(path, std::string("the data file format '") + nio->dataFNFormat +
                                  "' is not one integer conversion such as %d or %03d");
      add(resolve(*name), 0);
    }
  } else if (nio->dataFNArr && nio->dataFNArr->len > 0) {
    for (unsigned i = 0; i < nio->dataFNArr->len; ++i) add(resolve(nio->dataFN[i]), 0);
  } else {
    const off_t start = ftello(header);
    if (start < 0) throw FileError(path, std::string("cannot find where the data start: ") + std::strerror(errno));
    add(path, uint64_t(start));
  }
  return out;
}

// The bytes a bzip2 stream (from s.start) decodes to, counted without keeping them, stopping once `enough`
// are seen; a damaged stream counts what it gave before the damage.
uint64_t bzip2_decoded_bytes(const DataSegment& s, uint64_t enough) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(s.file.c_str(), "rb"));
  if (!f || fseeko(f.get(), off_t(s.start), SEEK_SET) != 0) return 0;
  bz_stream z{};
  if (BZ2_bzDecompressInit(&z, 0, 0) != BZ_OK) return 0;
  std::vector<char> in(1 << 16), out(1 << 16);
  uint64_t total = 0;
  int status = BZ_OK;
  while (status == BZ_OK && total < enough) {
    if (z.avail_in == 0) {
      z.avail_in = unsigned(std::fread(in.data(), 1, in.size(), f.get()));
      z.next_in = in.data();
      if (z.avail_in == 0) break;
    }
    z.next_out = out.data();
    z.avail_out = unsigned(out.size());
    status = BZ2_bzDecompress(&z);
    total += out.size() - z.avail_out;
  }
  BZ2_bzDecompressEnd(&z);
  return total;
}

// The header's facts the reader needs for streaming; filled by precheck().
std::optional<NrrdDataLayout> streamable(const std::filesystem::path& path, const Nrrd* n, const NrrdIoState* nio,
                                         const std::vector<DataSegment>& segments, Extent3 extent, uint32_t steps);

// Reads the header only, from our own FILE so that for attached raw data the position where the data
// starts is known and the file's length can be checked against the header before anything is allocated.
// Returns where the data are when they can be read a step at a time (NrrdDataLayout).
std::optional<NrrdDataLayout> precheck(const std::filesystem::path& path) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  // Only NRRD itself goes to teem: nrrdRead also tries its text, PNM, VTK, PNG and EPS readers on a file
  // without the magic, and some of those leak on malformed input (found by fuzz/nrrd_fuzz).
  char magic[8] = {};
  if (std::fread(magic, 1, sizeof magic, f.get()) != sizeof magic || std::memcmp(magic, "NRRD000", 7) != 0 ||
      magic[7] < '1' || magic[7] > '5')
    throw FileError(path, "not a NRRD file: it does not start with the magic \"NRRD0001\"..\"NRRD0005\"");
  std::rewind(f.get());
  NrrdOwned n(nrrdNew());
  NrrdIo nio(nrrdIoStateNew());
  nio->skipData = AIR_TRUE;
  std::string dir = path.parent_path().empty() ? "." : path.parent_path().string();
  nio->path = airStrdup(dir.c_str());
  if (nrrdRead(n.get(), f.get(), nio.get()) != 0)
    throw FileError(path, "not a readable NRRD header: " + take_teem_error());
  auto [extent, steps] = check_header(path, n.get());
  const uint64_t needed = *checked_product(extent.x, extent.y, extent.z, steps, nrrdTypeSize[n->type]);
  const std::string described = "the header describes " + extent.to_string() + " x " + std::to_string(steps) +
                                " step(s) of " + airEnumStr(nrrdType, n->type) + " = " + std::to_string(needed) +
                                " bytes of data";
  const std::vector<DataSegment> segments = data_segments(path, f.get(), nio.get());
  const NrrdEncoding* encoding = nio->encoding;
  if (encoding == nrrdEncodingRaw && segments.size() == 1 && segments[0].file == path && nio->byteSkip == 0 &&
      nio->lineSkip == 0) {
    const uint64_t held = segments[0].bytes;
    if (held != needed)
      throw FileError(path, described + ", the file holds " + std::to_string(held) + " bytes after the header");
    return streamable(path, n.get(), nio.get(), segments, extent, steps);
  }
  // teem allocates the header's claim before it reads a byte of data, so the claim is held to what the
  // stored bytes can decode to (a 100-byte gzip file claiming 8 GB was found by fuzz/nrrd_fuzz).
  uint64_t stored = 0;
  for (const DataSegment& s : segments) stored = checked_add(stored, s.bytes).value_or(UINT64_MAX);
  uint64_t most = 0;
  if (encoding == nrrdEncodingRaw) {
    most = stored;
  } else if (encoding == nrrdEncodingAscii) {  // a value is at least one character, and values are separated
    most = checked_mul(stored / 2 + 1, nrrdTypeSize[n->type]).value_or(UINT64_MAX);
  } else if (encoding == nrrdEncodingHex) {  // two characters per byte
    most = stored / 2;
  } else if (encoding == nrrdEncodingGzip) {
    most = checked_mul(stored, kMaxDeflateRatio).value_or(UINT64_MAX);
  } else if (encoding == nrrdEncodingBzip2) {  // no useful ratio bound: count what the streams hold, up to the claim
    for (const DataSegment& s : segments) {
      most += bzip2_decoded_bytes(s, needed - std::min(most, needed));
      if (most >= needed) break;
    }
  } else {
    throw FileError(path, std::string("NRRD encoding '") + encoding->name +
                              "' is not supported (raw, ascii, hex, gzip and bzip2 are): the size of its data "
                              "cannot be checked before teem allocates it");
  }
  if (needed > most)
    throw FileError(path, described + ", more than the " + std::to_string(stored) + " stored bytes of " +
                              nio->encoding->name + " data can hold (at most " + std::to_string(most) + ")");
  return streamable(path, n.get(), nio.get(), segments, extent, steps);
}

// Voxel type and spacing as read_nrrd() gives them; the source type a recorded range implies.
void describe_layout(const std::filesystem::path& path, const Nrrd* n, StepLayout& l) {
  const VoxelType type = *voxel_type(n->type);
  l.spacing = {axis_spacing(n, 0), axis_spacing(n, 1), axis_spacing(n, 2)};
  // An 8-bit file with a recorded range holds codes of that range (load_animation keeps them as they
  // are); its values as read are the codes themselves, of type uint8.
  if (type == VoxelType::U8) l.recorded_range = recorded_range(path, n);
  l.source_type = l.recorded_range ? VoxelType::U8 : recorded_source_type(path, n).value_or(type);
}

std::optional<NrrdDataLayout> streamable(const std::filesystem::path& path, const Nrrd* n, const NrrdIoState* nio,
                                         const std::vector<DataSegment>& segments, Extent3 extent, uint32_t steps) {
  const bool raw = nio->encoding == nrrdEncodingRaw, gzip = nio->encoding == nrrdEncodingGzip;
  if (!(raw || gzip) || segments.size() != 1 || segments[0].file != path || nio->byteSkip != 0 || nio->lineSkip != 0)
    return std::nullopt;
  const VoxelType type = *voxel_type(n->type);
  // Multi-byte data need a known byte order (teem refuses the file without one, and so does read_nrrd).
  if (voxel_bytes(type) > 1 && nio->endian != airEndianLittle && nio->endian != airEndianBig) return std::nullopt;
  NrrdDataLayout d;
  d.layout.extent = extent;
  d.layout.steps = steps;
  describe_layout(path, n, d.layout);
  d.stored_type = type;
  d.big_endian = voxel_bytes(type) > 1 && nio->endian == airEndianBig;
  d.gzip = gzip;
  d.data_offset = segments[0].start;
  return d;
}

}  // namespace

std::optional<NrrdDataLayout> nrrd_data_layout(const std::filesystem::path& path) {
  nrrdStateVerboseIO = 0;
  return precheck(path);
}

Loaded read_nrrd(const std::filesystem::path& path, const Progress& progress) {
  nrrdStateVerboseIO = 0;
  precheck(path);
  NrrdOwned n(nrrdNew());
  if (nrrdLoad(n.get(), path.c_str(), nullptr) != 0)
    throw FileError(path, "reading the NRRD failed: " + take_teem_error());
  auto [extent, steps] = check_header(path, n.get());
  // Validate what teem actually read, not only what the header promised.
  uint64_t elements = *checked_product(extent.x, extent.y, extent.z, steps);
  if (n->data == nullptr || nrrdElementNumber(n.get()) != elements)
    throw FileError(path, "teem returned " + std::to_string(n->data ? nrrdElementNumber(n.get()) : 0) +
                              " voxels, the header describes " + std::to_string(elements));

  const VoxelType type = *voxel_type(n->type);
  Loaded out;
  FloatAnimation& a = out.data;
  a.extent = extent;
  StepLayout described;
  describe_layout(path, n.get(), described);
  a.spacing = described.spacing;
  out.recorded_range = described.recorded_range;
  a.source_type = described.source_type;
  const auto* bytes = static_cast<const uint8_t*>(n->data);
  const uint64_t step_bytes = extent.voxels() * voxel_bytes(type);
  a.steps.resize(steps);
  for (uint32_t t = 0; t < steps; ++t) {
    a.steps[t].resize(extent.voxels());
    // teem has already swapped the data to this host's byte order.
    convert_to_float(bytes + t * step_bytes, type, !host_is_little_endian(), extent.voxels(), a.steps[t].data());
    report(progress, "reading", t + 1, steps);
  }
  return out;
}

}  // namespace pvtc::io
