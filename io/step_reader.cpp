// The step readers behind open_step_reader() (io/load.cpp chooses one): raw files and attached NRRD data
// read a step at a time from the file, sequences a file at a time, and everything else read whole.
#include "io/step_reader.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "io/readers.h"
#include "io/voxel_convert.h"
#include "util/error.h"

namespace pvtc::io {

namespace {

std::string step_name(uint32_t t) { return "step " + std::to_string(t); }

// Stored voxels at a fixed offset per step: a raw file, or a NRRD's attached raw data.
class FileSteps final : public StepReader {
 public:
  FileSteps(std::filesystem::path path, StepLayout layout, VoxelType stored, bool big_endian, uint64_t offset)
      : path_(std::move(path)), layout_(layout), stored_(stored), big_endian_(big_endian), offset_(offset) {
    file_.reset(std::fopen(path_.c_str(), "rb"));
    if (!file_) throw FileError(path_, std::string("cannot open: ") + std::strerror(errno));
  }
  const StepLayout& layout() const override { return layout_; }
  bool streams() const override { return true; }
  std::vector<std::filesystem::path> files() const override { return {path_}; }
  uint64_t read(uint32_t t, uint64_t first, std::span<float> out) override {
    const size_t vb = voxel_bytes(stored_);
    const uint64_t at = offset_ + (uint64_t(t) * layout_.extent.voxels() + first) * vb;
    buffer_.resize(out.size() * vb);
    if (fseeko(file_.get(), off_t(at), SEEK_SET) != 0 ||
        std::fread(buffer_.data(), 1, buffer_.size(), file_.get()) != buffer_.size())
      throw FileError(path_, "read failed in " + step_name(t) + ": " +
                                 (std::ferror(file_.get()) ? std::strerror(errno) : "unexpected end of file"));
    convert_to_float(buffer_.data(), stored_, big_endian_, out.size(), out.data());
    return 0;
  }

 private:
  std::filesystem::path path_;
  StepLayout layout_;
  VoxelType stored_;
  bool big_endian_;
  uint64_t offset_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::vector<uint8_t> buffer_;
};

// A NRRD's attached gzip data, inflated as the steps are asked for; going back starts the stream again.
class GzipSteps final : public StepReader {
 public:
  GzipSteps(std::filesystem::path path, const NrrdDataLayout& d) : path_(std::move(path)), d_(d) { rewind(); }
  ~GzipSteps() override {
    if (gz_) gzclose(gz_);
  }
  const StepLayout& layout() const override { return d_.layout; }
  bool streams() const override { return true; }
  std::vector<std::filesystem::path> files() const override { return {path_}; }
  uint64_t read(uint32_t t, uint64_t first, std::span<float> out) override {
    const size_t vb = voxel_bytes(d_.stored_type);
    const uint64_t at = d_.inflated_offset + (uint64_t(t) * d_.layout.extent.voxels() + first) * vb;
    if (at < position_) rewind();
    while (position_ < at) {  // skipped data are inflated and dropped
      buffer_.resize(std::min<uint64_t>(at - position_, 1 << 20));
      inflate(t);
    }
    buffer_.resize(out.size() * vb);
    inflate(t);
    convert_to_float(buffer_.data(), d_.stored_type, d_.big_endian, out.size(), out.data());
    return 0;
  }

 private:
  void rewind() {
    if (gz_) gzclose(gz_);
    gz_ = nullptr;
    position_ = 0;
    // gzdopen reads from a descriptor positioned where the data start, and closes it.
    const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw FileError(path_, std::string("cannot open: ") + std::strerror(errno));
    if (lseek(fd, off_t(d_.data_offset), SEEK_SET) < 0) {
      const int e = errno;
      ::close(fd);
      throw FileError(path_, std::string("cannot find the data: ") + std::strerror(e));
    }
    gz_ = gzdopen(fd, "rb");
    if (!gz_) {
      ::close(fd);
      throw FileError(path_, "cannot start inflating the gzip data");
    }
    gzbuffer(gz_, 1 << 17);
  }
  // Fills buffer_ from the stream (t names the step in errors).
  void inflate(uint32_t t) {
    size_t done = 0;
    while (done < buffer_.size()) {
      const unsigned want = unsigned(std::min<size_t>(buffer_.size() - done, 1u << 30));
      const int got = gzread(gz_, buffer_.data() + done, want);
      if (got <= 0) {
        int code = 0;
        const char* why = gzerror(gz_, &code);
        throw FileError(path_, "the gzip data end or break in " + step_name(t) + ": " +
                                   (got == 0 ? std::string("unexpected end of data") : std::string(why)));
      }
      done += size_t(got);
    }
    position_ += done;
  }

  std::filesystem::path path_;
  NrrdDataLayout d_;
  gzFile gz_ = nullptr;
  uint64_t position_ = 0;  // bytes of data inflated so far
  std::vector<uint8_t> buffer_;
};

// Another reader's values as scale · v + offset, in double as the whole read computes them (NIfTI's
// scl_slope and scl_inter).
class ScaledSteps final : public StepReader {
 public:
  ScaledSteps(std::unique_ptr<StepReader> in, double scale, double offset)
      : in_(std::move(in)), scale_(scale), offset_(offset) {}
  const StepLayout& layout() const override { return in_->layout(); }
  bool streams() const override { return in_->streams(); }
  std::vector<std::filesystem::path> files() const override { return in_->files(); }
  uint64_t read(uint32_t t, uint64_t first, std::span<float> out) override {
    const uint64_t fill = in_->read(t, first, out);
    for (float& v : out) v = float(scale_ * double(v) + offset_);
    return fill;
  }

 private:
  std::unique_ptr<StepReader> in_;
  double scale_, offset_;
};

// A file a step, each read whole when its step is asked for. A range is recorded for the sequence only if
// every file records the same one, so it is known once every file has been read.
class SequenceSteps final : public StepReader {
 public:
  SequenceSteps(std::vector<std::filesystem::path> files, StepLayout first, ReadFile read)
      : files_(std::move(files)), layout_(first), read_(std::move(read)), ranges_(files_.size()) {}
  const StepLayout& layout() const override { return layout_; }
  bool streams() const override { return true; }
  std::vector<std::filesystem::path> files() const override { return files_; }
  uint64_t read(uint32_t t, uint64_t first, std::span<float> out) override {
    uint64_t file_fill = 0;
    if (t != current_) {  // a file is read whole once, however many chunks are asked for
      current_ = UINT32_MAX;
      one_ = read_(files_.at(t));
      check_sequence_step(files_, t, one_, layout_.extent);
      current_ = t;
      file_fill = one_.file_fill;
      note_range(t);
    }
    const std::vector<float>& s = one_.data.steps[0];
    std::copy(s.begin() + first, s.begin() + first + out.size(), out.begin());
    return file_fill;
  }

 private:
  void note_range(uint32_t t) {
    if (!ranges_[t]) {
      ranges_[t] = one_.recorded_range;
      if (++seen_ == files_.size()) {
        layout_.recorded_range = *ranges_[0];
        for (const auto& r : ranges_)
          if (*r != *ranges_[0]) layout_.recorded_range.reset();
      }
    }
  }

  std::vector<std::filesystem::path> files_;
  StepLayout layout_;
  ReadFile read_;
  std::vector<std::optional<std::optional<ValueRange>>> ranges_;  // per file, once read
  size_t seen_ = 0;
  uint32_t current_ = UINT32_MAX;  // the file in one_
  Loaded one_;
};

// An input read whole at open, handed out a step at a time.
class WholeSteps final : public StepReader {
 public:
  WholeSteps(std::vector<std::filesystem::path> files, Loaded loaded)
      : files_(std::move(files)), loaded_(std::move(loaded)) {
    const FloatAnimation& a = loaded_.data;
    layout_ = {a.extent, a.spacing, a.source_type, a.step_count(), loaded_.recorded_range, loaded_.metadata_range, {}};
  }
  const StepLayout& layout() const override { return layout_; }
  bool streams() const override { return false; }
  std::vector<std::filesystem::path> files() const override { return files_; }
  uint64_t read(uint32_t t, uint64_t first, std::span<float> out) override {
    const std::vector<float>& s = loaded_.data.steps.at(t);
    std::copy(s.begin() + first, s.begin() + first + out.size(), out.begin());
    // The file's fill voxels are NaN in the data already; their count belongs to the whole file.
    return t == 0 && first == 0 ? loaded_.file_fill : 0;
  }

 private:
  std::vector<std::filesystem::path> files_;
  Loaded loaded_;
  StepLayout layout_;
};

}  // namespace

void check_sequence_step(const std::vector<std::filesystem::path>& files, uint32_t t, const Loaded& one,
                         Extent3 first_extent) {
  if (one.data.step_count() != 1)
    throw FileError(files[t], "holds " + std::to_string(one.data.step_count()) +
                                  " steps; each file of a sequence must hold one step");
  if (one.data.extent != first_extent)
    throw FileError(files[t], "is " + one.data.extent.to_string() + " voxels, but the sequence's first file " +
                                  files[0].filename().string() + " is " + first_extent.to_string());
}

std::unique_ptr<StepReader> file_steps(const std::filesystem::path& path, const StepLayout& layout, VoxelType stored,
                                       bool big_endian, uint64_t offset) {
  return std::make_unique<FileSteps>(path, layout, stored, big_endian, offset);
}

std::unique_ptr<StepReader> nrrd_steps(const std::filesystem::path& path, const NrrdDataLayout& d) {
  if (d.gzip) return std::make_unique<GzipSteps>(path, d);
  return file_steps(path, d.layout, d.stored_type, d.big_endian, d.data_offset);
}

std::unique_ptr<StepReader> scaled_steps(std::unique_ptr<StepReader> in, double scale, double offset) {
  return std::make_unique<ScaledSteps>(std::move(in), scale, offset);
}

std::unique_ptr<StepReader> sequence_steps(std::vector<std::filesystem::path> files, StepLayout first, ReadFile read) {
  return std::make_unique<SequenceSteps>(std::move(files), first, std::move(read));
}

std::unique_ptr<StepReader> whole_steps(std::vector<std::filesystem::path> files, Loaded loaded) {
  return std::make_unique<WholeSteps>(std::move(files), std::move(loaded));
}

Loaded read_all(StepReader& r, const Progress& progress) {
  Loaded out;
  const StepLayout& l = r.layout();
  out.data.extent = l.extent;
  out.data.spacing = l.spacing;
  out.data.source_type = l.source_type;
  out.data.steps.resize(l.steps);
  for (uint32_t t = 0; t < l.steps; ++t) {
    out.data.steps[t].resize(l.extent.voxels());
    out.file_fill += r.read(t, out.data.steps[t]);
    report(progress, "reading", t + 1, l.steps);
  }
  out.recorded_range = l.recorded_range;  // a sequence's is known once every file was read
  out.metadata_range = l.metadata_range;
  return out;
}

}  // namespace pvtc::io
