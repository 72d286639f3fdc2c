// DICOM input through GDCM: one file (a single slice, or a multi-frame file: frames over z, or over z and
// time with --frames-per-step or the file's Number of Temporal Positions), or a series of single-slice
// files in a folder (or pattern): slices sorted along the slice normal by Image Position (Patient), steps
// by Temporal Position Identifier (or --frames-per-step slices each, in file order). Rescale slope and
// intercept are applied; spacing from Pixel Spacing and the distance between slice positions. GDCM's own
// warnings and errors go into the FileError instead of stderr.
#include <gdcmAttribute.h>
#include <gdcmExplicitDataElement.h>
#include <gdcmImageReader.h>
#include <gdcmImplicitDataElement.h>
#include <gdcmReader.h>
#include <gdcmTrace.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>

#include "io/readers.h"
#include "util/checked.h"
#include "util/error.h"
#include "util/isolated.h"

namespace pvtc::io {

namespace {

// GDCM's diagnostics, collected per read (GDCM prints them to std::cerr otherwise).
std::ostringstream& gdcm_messages() {
  static std::ostringstream messages;
  static std::once_flag once;
  std::call_once(once, [] {
    gdcm::Trace::SetStream(messages);
    gdcm::Trace::DebugOff();
    gdcm::Trace::WarningOff();
  });
  return messages;
}

std::string gdcm_said() {
  std::string s = gdcm_messages().str();
  gdcm_messages().str("");
  for (char& c : s)
    if (c == '\n') c = ' ';
  if (s.size() > 600) s = s.substr(0, 600) + " ...";
  return s.empty() ? "" : " (GDCM: " + s + ")";
}

struct Frames {
  std::filesystem::path path;
  uint32_t x = 0, y = 0, frames = 0;
  double spacing[3] = {1, 1, 1};
  double origin[3] = {0, 0, 0};
  double normal[3] = {0, 0, 1};
  double slope = 1, intercept = 0;
  int temporal = -1;           // Temporal Position Identifier, -1 if absent
  int temporal_positions = 0;  // Number of Temporal Positions, 0 if absent
  int instance = 0;
  VoxelType type = VoxelType::F32;
  std::vector<float> values;  // frames × y × x, rescaled
};

template <uint16_t G, uint16_t E>
int int_tag(const gdcm::DataSet& ds, int otherwise) {
  if (!ds.FindDataElement(gdcm::Tag(G, E))) return otherwise;
  gdcm::Attribute<G, E> a;
  a.SetFromDataSet(ds);
  return int(a.GetValue());
}

template <typename T>
void widen(const char* bytes, size_t n, float* out) {
  for (size_t i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, bytes + i * sizeof(T), sizeof(T));
    out[i] = float(v);
  }
}

// The bytes of one pixel of scalar type `pf`, and the voxel type it converts to without loss (`type` is
// left as it is, F32, where a float holds it).
size_t pixel_bytes(const gdcm::PixelFormat& pf, VoxelType& type, const std::filesystem::path& path) {
  switch (pf.GetScalarType()) {
    case gdcm::PixelFormat::UINT8:
      type = VoxelType::U8;
      return 1;
    case gdcm::PixelFormat::INT8:
      return 1;
    case gdcm::PixelFormat::UINT16:
      type = VoxelType::U16;
      return 2;
    case gdcm::PixelFormat::INT16:
      type = VoxelType::I16;
      return 2;
    case gdcm::PixelFormat::UINT32:
    case gdcm::PixelFormat::INT32:
      type = VoxelType::F64;
      return 4;
    case gdcm::PixelFormat::FLOAT32:
      return 4;
    case gdcm::PixelFormat::FLOAT64:
      type = VoxelType::F64;
      return 8;
    default:
      throw FileError(path, "pixel format with " + std::to_string(pf.GetBitsAllocated()) +
                                " bits allocated is not supported (8, 16, 32 and 64 are)");
  }
}

// The decoded size of the pixel data, held to what the file can hold before it is allocated: its length
// when the pixel data are stored as they are, deflate's 1032-fold bound when they are compressed.
uint64_t checked_pixel_size(const gdcm::ImageReader& reader, const Frames& f, size_t bytes) {
  const gdcm::Image& im = reader.GetImage();
  const gdcm::TransferSyntax& ts = im.GetTransferSyntax();
  std::error_code ec;
  const uint64_t file_bytes = std::filesystem::file_size(f.path, ec);
  const auto need = checked_product(f.x, f.y, f.frames, bytes);
  const uint64_t most = ts.IsEncapsulated() ? file_bytes * kMaxDeflateRatio : file_bytes;
  if (!need || *need > most || im.GetBufferLength() != *need)
    throw FileError(f.path, "the header describes " + std::to_string(f.x) + "x" + std::to_string(f.y) + " x " +
                                std::to_string(f.frames) + " frame(s) of " + std::to_string(bytes) +
                                "-byte pixels, more than the file's " + std::to_string(file_bytes) + " bytes can hold");
  // Validated: the decoded pixels, and their floats in three copies (frames, steps, hand-over).
  expect_memory(*need + 3 * (*need / bytes) * sizeof(float));
  // GDCM reads a file cut short inside its pixel data without complaint (the missing bytes read as zero):
  // the file must be as long as the meta header and the data set GDCM parsed encode to.
  const gdcm::File& file = reader.GetFile();
  const uint64_t encoded = uint64_t(file.GetHeader().GetFullLength()) +
                           uint32_t(ts.GetNegociatedType() == gdcm::TransferSyntax::Implicit
                                        ? file.GetDataSet().GetLength<gdcm::ImplicitDataElement>()
                                        : file.GetDataSet().GetLength<gdcm::ExplicitDataElement>());
  if (!ts.IsEncapsulated() && encoded > file_bytes)
    throw FileError(f.path, "holds " + std::to_string(file_bytes) +
                                " bytes, but its elements (pixel data included) "
                                "take " +
                                std::to_string(encoded) + " (a truncated file?)");
  return *need;
}

// The decoded pixels of scalar type `pf` as floats.
void widen_pixels(const gdcm::PixelFormat& pf, const std::vector<char>& buffer, std::vector<float>& values) {
  switch (pf.GetScalarType()) {
    case gdcm::PixelFormat::UINT8:
      return widen<uint8_t>(buffer.data(), values.size(), values.data());
    case gdcm::PixelFormat::INT8:
      return widen<int8_t>(buffer.data(), values.size(), values.data());
    case gdcm::PixelFormat::UINT16:
      return widen<uint16_t>(buffer.data(), values.size(), values.data());
    case gdcm::PixelFormat::INT16:
      return widen<int16_t>(buffer.data(), values.size(), values.data());
    case gdcm::PixelFormat::UINT32:
      return widen<uint32_t>(buffer.data(), values.size(), values.data());
    case gdcm::PixelFormat::INT32:
      return widen<int32_t>(buffer.data(), values.size(), values.data());
    case gdcm::PixelFormat::FLOAT32:
      return widen<float>(buffer.data(), values.size(), values.data());
    default:
      return widen<double>(buffer.data(), values.size(), values.data());
  }
}

// Where the frames lie and what they mean: the rescale (applied to the values), spacing, origin, slice
// normal and the series' tags.
void read_placement(const gdcm::ImageReader& reader, Frames& f) {
  const gdcm::Image& im = reader.GetImage();
  f.slope = std::isfinite(im.GetSlope()) && im.GetSlope() != 0 ? im.GetSlope() : 1;
  f.intercept = std::isfinite(im.GetIntercept()) ? im.GetIntercept() : 0;
  if (f.slope != 1 || f.intercept != 0) {
    f.type = VoxelType::F32;
    for (float& v : f.values) v = float(f.slope * double(v) + f.intercept);
  }
  for (int i = 0; i < 3; ++i) {
    const double s = im.GetSpacing(unsigned(i));
    f.spacing[i] = std::isfinite(s) && s > 0 ? s : 1;
    f.origin[i] = std::isfinite(im.GetOrigin(unsigned(i))) ? im.GetOrigin(unsigned(i)) : 0;
  }
  const double* dc = im.GetDirectionCosines();
  if (dc) {
    const double n[3] = {dc[1] * dc[5] - dc[2] * dc[4], dc[2] * dc[3] - dc[0] * dc[5], dc[0] * dc[4] - dc[1] * dc[3]};
    if (std::isfinite(n[0] + n[1] + n[2]) && n[0] * n[0] + n[1] * n[1] + n[2] * n[2] > 0.5)
      std::copy(n, n + 3, f.normal);
  }
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  f.temporal = int_tag<0x0020, 0x0100>(ds, -1);
  f.temporal_positions = int_tag<0x0020, 0x0105>(ds, 0);
  f.instance = int_tag<0x0020, 0x0013>(ds, 0);
}

Frames read_frames(const std::filesystem::path& path) {
  gdcm_messages();
  Frames f;
  f.path = path;
  gdcm::ImageReader reader;
  reader.SetFileName(path.c_str());
  if (!reader.Read()) throw FileError(path, "not a readable DICOM image" + gdcm_said());
  const gdcm::Image& im = reader.GetImage();
  const gdcm::PixelFormat& pf = im.GetPixelFormat();
  const gdcm::TransferSyntax& ts = im.GetTransferSyntax();
  if (pf.GetSamplesPerPixel() != 1)
    throw FileError(path, std::to_string(pf.GetSamplesPerPixel()) +
                              " samples per pixel (colour); only single-sample (monochrome) images are read");
  const unsigned nd = im.GetNumberOfDimensions();
  f.x = im.GetDimension(0);
  f.y = im.GetDimension(1);
  f.frames = nd >= 3 ? im.GetDimension(2) : 1;
  if (f.x == 0 || f.y == 0 || f.frames == 0) throw FileError(path, "an image of no pixels");
  const size_t bytes = pixel_bytes(pf, f.type, path);
  std::vector<char> buffer(checked_pixel_size(reader, f, bytes));
  if (!im.GetBuffer(buffer.data()))
    throw FileError(path, std::string("the pixel data in transfer syntax ") + ts.GetString() + " (" +
                              gdcm::TransferSyntax::GetTSString(ts) +
                              ") cannot be decoded here (GDCM lacks the codec, or the data are damaged)" + gdcm_said());
  f.values.resize(buffer.size() / bytes);
  widen_pixels(pf, buffer, f.values);
  read_placement(reader, f);
  gdcm_said();  // warnings of a file that was read are dropped
  return f;
}

double along_normal(const Frames& f) {
  return f.origin[0] * f.normal[0] + f.origin[1] * f.normal[1] + f.origin[2] * f.normal[2];
}

Loaded from_multiframe(Frames f, const LoadOptions& opt) {
  uint32_t per_step = f.frames;
  if (opt.frames_per_step > 0)
    per_step = opt.frames_per_step;
  else if (f.temporal_positions > 1 && f.frames % uint32_t(f.temporal_positions) == 0)
    per_step = f.frames / uint32_t(f.temporal_positions);
  if (f.frames % per_step != 0)
    throw FileError(f.path, "holds " + std::to_string(f.frames) + " frames, not a multiple of " +
                                std::to_string(per_step) + " frames per step");
  const uint32_t steps = f.frames / per_step;
  check_step_count(f.path, steps);
  Loaded out;
  FloatAnimation& a = out.data;
  a.extent = {f.x, f.y, per_step};
  a.spacing = {f.spacing[0], f.spacing[1], f.spacing[2]};
  a.source_type = f.type;
  const size_t n = a.extent.voxels();
  for (uint32_t t = 0; t < steps; ++t)
    a.steps.emplace_back(f.values.begin() + ptrdiff_t(t * n), f.values.begin() + ptrdiff_t((t + 1) * n));
  return out;
}

}  // namespace

Loaded read_dicom(const std::vector<std::filesystem::path>& files, const LoadOptions& opt) {
  if (files.size() == 1) return from_multiframe(read_frames(files[0]), opt);
  std::vector<Frames> slices;
  for (size_t i = 0; i < files.size(); ++i) {
    slices.push_back(read_frames(files[i]));
    const Frames& s = slices.back();
    if (s.frames != 1)
      throw FileError(s.path, "a multi-frame file in a series; a series' files must each hold one slice");
    if (s.x != slices[0].x || s.y != slices[0].y)
      throw FileError(s.path, "is " + std::to_string(s.x) + "x" + std::to_string(s.y) +
                                  " pixels, but the series' first "
                                  "file " +
                                  files[0].filename().string() + " is " + std::to_string(slices[0].x) + "x" +
                                  std::to_string(slices[0].y));
    report(opt.progress, "reading slices", i + 1, files.size());
  }
  // Steps: by Temporal Position Identifier when every slice has one, else --frames-per-step slices each
  // in file order, else one step.
  std::map<int, std::vector<Frames*>> by_time;
  const bool temporal = std::all_of(slices.begin(), slices.end(), [](const Frames& s) { return s.temporal >= 0; });
  for (size_t i = 0; i < slices.size(); ++i) {
    int key = 0;
    if (opt.frames_per_step > 0)
      key = int(i / opt.frames_per_step);
    else if (temporal)
      key = slices[i].temporal;
    by_time[key].push_back(&slices[i]);
  }
  const size_t per_step = by_time.begin()->second.size();
  check_step_count(files[0], by_time.size());
  Loaded out;
  FloatAnimation& a = out.data;
  a.extent = {slices[0].x, slices[0].y, uint32_t(per_step)};
  a.source_type = slices[0].type;
  std::vector<double> first_positions;
  for (auto& [time, step] : by_time) {
    if (step.size() != per_step)
      throw FileError(step[0]->path, "step " + std::to_string(time) + " of the series has " +
                                         std::to_string(step.size()) + " slices, the first step " +
                                         std::to_string(per_step));
    std::stable_sort(step.begin(), step.end(),
                     [](const Frames* p, const Frames* q) { return along_normal(*p) < along_normal(*q); });
    std::vector<double> positions;
    for (const Frames* s : step) positions.push_back(along_normal(*s));
    for (size_t k = 1; k < positions.size(); ++k)
      if (std::fabs(positions[k] - positions[k - 1]) < 1e-6)
        throw FileError(step[k]->path, "lies at the same slice position (" + std::to_string(positions[k]) + ") as " +
                                           step[k - 1]->path.filename().string() +
                                           "; a 4D series needs Temporal Position Identifier (0020,0100) or "
                                           "--frames-per-step");
    if (first_positions.empty()) first_positions = positions;
    std::vector<float> v;
    v.reserve(a.extent.voxels());
    for (const Frames* s : step) v.insert(v.end(), s->values.begin(), s->values.end());
    a.steps.push_back(std::move(v));
  }
  const double dz =
      per_step > 1 ? (first_positions.back() - first_positions.front()) / double(per_step - 1) : slices[0].spacing[2];
  a.spacing = {slices[0].spacing[0], slices[0].spacing[1], std::isfinite(dz) && dz > 0 ? dz : 1.0};
  return out;
}

std::vector<std::string> list_dicom_series(const std::vector<std::filesystem::path>& files) {
  gdcm_messages();
  std::vector<std::string> lines{
      "DICOM " + std::string(files.size() == 1 ? "file" : "series of " + std::to_string(files.size()) + " files") +
      " (file: columns x rows x frames, temporal position, image position):"};
  for (const auto& path : files) {
    gdcm::Reader reader;
    reader.SetFileName(path.c_str());
    if (!reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010)))
      throw FileError(path, "not a readable DICOM file" + gdcm_said());
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    std::string line = path.filename().string() + ": " + std::to_string(int_tag<0x0028, 0x0011>(ds, 0)) + "x" +
                       std::to_string(int_tag<0x0028, 0x0010>(ds, 0)) + " x " +
                       std::to_string(int_tag<0x0028, 0x0008>(ds, 1)) + " frame(s)";
    if (int tp = int_tag<0x0020, 0x0100>(ds, -1); tp >= 0) line += ", temporal position " + std::to_string(tp);
    if (ds.FindDataElement(gdcm::Tag(0x0020, 0x0032))) {
      gdcm::Attribute<0x0020, 0x0032> ipp;
      ipp.SetFromDataSet(ds);
      std::ostringstream p;
      p << ", position (" << ipp[0] << ", " << ipp[1] << ", " << ipp[2] << ")";
      line += p.str();
    }
    lines.push_back(line);
  }
  gdcm_said();
  return lines;
}

}  // namespace pvtc::io
