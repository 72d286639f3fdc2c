// NIfTI-1 (and NIfTI-2) input through libnifti2: .nii and .nii.gz, 3D or 4D (dim[4] = time), spacing from
// pixdim[1..3], the scl_slope/scl_inter scaling applied. Sizes are validated from the header before the
// data is read, and an uncompressed file's length is checked against them.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include <nifti2_io.h>
#include <zlib.h>

#include "io/readers.h"
#include "io/stderr_capture.h"
#include "io/voxel_convert.h"
#include "util/checked.h"
#include "util/error.h"

namespace pvtc::io {

namespace {

struct ImageFreer {
  void operator()(nifti_image* im) const { nifti_image_free(im); }
};
using NiftiImage = std::unique_ptr<nifti_image, ImageFreer>;

std::optional<VoxelType> voxel_type(int datatype) {
  switch (datatype) {
    case DT_UINT8:
      return VoxelType::U8;
    case DT_INT16:
      return VoxelType::I16;
    case DT_UINT16:
      return VoxelType::U16;
    case DT_FLOAT32:
      return VoxelType::F32;
    case DT_FLOAT64:
      return VoxelType::F64;
    default:
      return std::nullopt;
  }
}

double spacing_of(double pixdim) {
  double s = std::fabs(pixdim);
  return std::isfinite(s) && s > 0 ? s : 1.0;
}

struct GzCloser {
  void operator()(gzFile f) const { gzclose(f); }
};

template <typename T>
T field(const uint8_t* p, bool swapped) {
  uint8_t b[sizeof(T)];
  for (size_t i = 0; i < sizeof(T); ++i) b[i] = p[swapped ? sizeof(T) - 1 - i : i];
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

// libnifti trusts dim[0] of a NIfTI-2 header: one of 6.3 million made nifti_convert_n2hdr2nim write far
// past its stack copy of the header (found by fuzz/nifti_fuzz). So the header is read here first (zlib
// reads plain and gzip files alike) and must be NIfTI-1/ANALYZE (sizeof_hdr 348, int16 dims at byte 40)
// or NIfTI-2 (540, int64 dims at byte 16) in either byte order, with dim[0] in 1..7 in that order.
void precheck_header(const std::filesystem::path& path) {
  std::unique_ptr<gzFile_s, GzCloser> f(gzopen(path.c_str(), "rb"));
  if (!f) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  uint8_t h[540] = {};
  const int got = gzread(f.get(), h, sizeof h);
  if (got < 0) throw FileError(path, "cannot read the NIfTI header (a damaged gzip stream?)");
  for (bool swapped : {false, true}) {
    const int32_t size = field<int32_t>(h, swapped);
    if (size != 348 && size != 540) continue;
    if (got < size)
      throw FileError(path, "holds " + std::to_string(got) + " bytes, less than its " + std::to_string(size) +
                                "-byte NIfTI header");
    const int64_t dim0 = size == 348 ? field<int16_t>(h + 40, swapped) : field<int64_t>(h + 16, swapped);
    if (dim0 < 1 || dim0 > 7)
      throw FileError(path, "dim[0] = " + std::to_string(dim0) + " is not in 1..7 (a damaged NIfTI header)");
    return;
  }
  throw FileError(path,
                  "not a NIfTI file: sizeof_hdr is neither 348 (NIfTI-1, ANALYZE) nor 540 (NIfTI-2) in "
                  "either byte order");
}

// The header, read and checked by libnifti and against the file's length before any voxel is read.
struct NiftiHeader {
  NiftiImage im;
  VoxelType type = VoxelType::U8;
  Extent3 extent;
  uint32_t steps = 0;
  bool at_end = false;  // the data are the file's last bytes (a negative offset)
  uint64_t data_bytes = 0;
  int64_t file_bytes = 0;  // of im->iname; compressed where gzip
  StepLayout layout() const {
    StepLayout l;
    l.extent = extent;
    l.spacing = {spacing_of(im->pixdim[1]), spacing_of(im->pixdim[2]), spacing_of(im->pixdim[3])};
    l.source_type = scaled() ? VoxelType::F32 : type;
    l.steps = steps;
    // cal_min/cal_max: the display range, in the scaled values' units, when it is one (both 0: unset).
    const double lo = im->cal_min, hi = im->cal_max;
    if (std::isfinite(lo) && std::isfinite(hi) && hi > lo) l.metadata_range = ValueRange{lo, hi, l.source_type};
    return l;
  }
  // Scaled data are real values whatever the stored type; NIfTI says a slope of 0 means "unscaled".
  bool scaled() const {
    const double slope = im->scl_slope, inter = im->scl_inter;
    return std::isfinite(slope) && slope != 0 && std::isfinite(inter) && (slope != 1 || inter != 0);
  }
};

NiftiHeader read_header(const std::filesystem::path& path) {
  nifti_set_debug_level(0);
  precheck_header(path);
  // libnifti prints its reasons to stderr ("** ERROR: ..."); they go into the error message instead.
  NiftiImage im;
  std::string said;
  {
    StderrCapture capture;
    im.reset(nifti_image_read(path.c_str(), 0));
    said = capture.text();
  }
  if (!im)
    throw FileError(path, "not a readable NIfTI file (the header is invalid or the name lacks .nii/.nii.gz)" +
                              library_said("libnifti", said));
  auto type = voxel_type(im->datatype);
  if (!type)
    throw FileError(path, std::string("NIfTI datatype ") + nifti_datatype_string(im->datatype) + " (" +
                              std::to_string(im->datatype) +
                              ") is not supported (uint8, int16, uint16, float32, "
                              "float64 are)");
  const int64_t ndim = im->dim[0];
  if (ndim < 1 || ndim > 7) throw FileError(path, "dim[0] = " + std::to_string(ndim) + " is not in 1..7");
  int64_t d[8] = {ndim, 1, 1, 1, 1, 1, 1, 1};
  for (int64_t i = 1; i <= ndim; ++i) {
    d[i] = im->dim[i];
    if (d[i] < 1 || d[i] > std::numeric_limits<uint32_t>::max())
      throw FileError(path, "dim[" + std::to_string(i) + "] = " + std::to_string(d[i]) + " is not a usable size");
  }
  for (int i = 5; i <= 7; ++i)
    if (d[i] != 1)
      throw FileError(path, "dim[" + std::to_string(i) + "] = " + std::to_string(d[i]) +
                                ": only 3D and 4D (time in dim[4]) images are supported");
  const Extent3 extent{uint32_t(d[1]), uint32_t(d[2]), uint32_t(d[3])};
  const uint32_t steps = uint32_t(d[4]);
  check_step_count(path, steps);
  auto data_bytes = checked_product(extent.x, extent.y, extent.z, steps, voxel_bytes(*type));
  if (!data_bytes || uint64_t(im->nvox) != *checked_product(extent.x, extent.y, extent.z, steps))
    throw FileError(path, "the header's sizes overflow or disagree with its voxel count");

  // libnifti reads a negative offset (a vox_offset it converts to a negative int) as "the data are the
  // file's last bytes"; that case once skipped the length check and a 448-byte file had libnifti allocate
  // 19 TB (found by fuzz/nifti_fuzz).
  const int64_t size = nifti_get_filesize(im->iname);
  const bool at_end = im->iname_offset < 0;
  const auto needed = at_end ? data_bytes : checked_add(uint64_t(im->iname_offset), *data_bytes);
  const std::string described = "the header describes " + extent.to_string() + " x " + std::to_string(steps) +
                                " step(s) of " + std::string(to_string(*type)) + " at offset " +
                                std::to_string(im->iname_offset) + ": " + std::to_string(needed ? *needed : 0) +
                                " bytes, ";
  if (!nifti_is_gzfile(im->iname)) {
    if (size < 0 || !needed || (at_end ? uint64_t(size) < *needed : uint64_t(size) != *needed))
      throw FileError(im->iname, described + "the file holds " + std::to_string(size));
  } else {
    // The voxels' size is unknown until they are inflated; a claim beyond deflate's limit is false, and
    // libnifti would allocate it before reading.
    auto most = checked_mul(uint64_t(std::max<int64_t>(size, 0)), kMaxDeflateRatio);
    if (size < 0 || !needed || !most || *needed > *most)
      throw FileError(im->iname, described + "more than the " + std::to_string(size) + " compressed bytes can hold");
  }
  return {std::move(im), *type, extent, steps, at_end, *data_bytes, size};
}

}  // namespace

Loaded read_nifti(const std::filesystem::path& path, const Progress& progress) {
  NiftiHeader h = read_header(path);
  nifti_image* im = h.im.get();
  std::string said;
  int loaded;
  {
    StderrCapture capture;
    loaded = nifti_image_load(im);
    said = capture.text();
  }
  if (loaded != 0 || im->data == nullptr)
    throw FileError(im->iname, "reading the voxels failed (the file is shorter than its header says, or corrupt)" +
                                   library_said("libnifti", said));

  Loaded out;
  FloatAnimation& a = out.data;
  const StepLayout l = h.layout();
  a.extent = l.extent;
  a.spacing = l.spacing;
  a.source_type = l.source_type;
  out.metadata_range = l.metadata_range;
  const double slope = im->scl_slope, inter = im->scl_inter;
  const bool scaled = h.scaled();
  const auto* bytes = static_cast<const uint8_t*>(im->data);
  const uint64_t step_bytes = l.extent.voxels() * voxel_bytes(h.type);
  a.steps.resize(l.steps);
  for (uint32_t t = 0; t < l.steps; ++t) {
    auto& s = a.steps[t];
    s.resize(l.extent.voxels());
    // libnifti has swapped the data to this host's byte order.
    convert_to_float(bytes + t * step_bytes, h.type, !host_is_little_endian(), s.size(), s.data());
    if (scaled)
      for (float& v : s) v = float(slope * double(v) + inter);
    report(progress, "reading", t + 1, l.steps);
  }
  return out;
}

std::unique_ptr<StepReader> nifti_steps(const std::filesystem::path& path) {
  const NiftiHeader h = read_header(path);
  const nifti_image* im = h.im.get();
  const bool gz = nifti_is_gzfile(im->iname);
  if (gz && h.at_end) return nullptr;  // where the data start is known only once the stream is inflated
  // libnifti has read the header only; the voxels are in the file's byte order.
  NrrdDataLayout d;
  d.layout = h.layout();
  d.stored_type = h.type;
  d.big_endian = im->byteorder == 2;  // libnifti's MSB_FIRST, defined for its own sources only
  d.gzip = gz;
  if (gz)
    d.inflated_offset = uint64_t(im->iname_offset);  // the whole file is one gzip stream, header included
  else
    d.data_offset = h.at_end ? uint64_t(h.file_bytes) - h.data_bytes : uint64_t(im->iname_offset);
  std::unique_ptr<StepReader> r = nrrd_steps(im->iname, d);
  return h.scaled() ? scaled_steps(std::move(r), im->scl_slope, im->scl_inter) : std::move(r);
}

}  // namespace pvtc::io
