#include "io/isolated_read.h"

#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <new>
#include <optional>
#include <span>
#include <type_traits>

#include "io/readers.h"
#include "util/error.h"
#include "util/isolated.h"
#include "util/module.h"

namespace pvtc::io {

namespace {

// The messages of the child's pipe.
constexpr char kProgress = 'P';  // u64 done, u64 total, the task's name
constexpr char kHeader = 'H';    // LoadedHeader
constexpr char kStep = 'S';      // one step: its StepPacking, then its values so packed
constexpr char kLine = 'L';      // one line of a listing
constexpr char kError = 'E';     // ErrorKind, u32 path length, the path, what()
constexpr char kDone = 'D';
constexpr char kLayout = 'Y';  // LayoutHeader, then StepLayout::metadata_problem
constexpr char kChunk = 'C';   // u64 file fill voxels, then the values as a kStep

// A StepLayout as it travels.
struct LayoutHeader {
  Extent3 extent;
  Spacing3 spacing;
  VoxelType source_type;
  uint32_t steps;
  bool has_recorded, has_metadata;
  ValueRange recorded, metadata;
};

// Both ends are the same program, so the header travels as it lies in memory.
struct LoadedHeader {
  Extent3 extent;
  Spacing3 spacing;
  VoxelType source_type;
  bool has_range;
  ValueRange range;
  uint64_t file_fill;
  uint64_t steps;
};

// A step's values travel in the narrowest type that holds every one of them bit for bit (most inputs are
// 8- or 16-bit integers widened to float): the hand-over's cost is its copies and the page faults of
// its buffers, in proportion to its bytes (docs/robustness.md, "Isolated parsers").
enum class StepPacking : uint8_t { U8, I16, U16, F32 };

// One pass: every value an integer (bit for bit: not -0.0f, not NaN) within int16 or uint16's range, and
// their least and greatest; then the narrowest type that holds them all.
StepPacking packing_of(const std::vector<float>& v) {
  float lo = 0, hi = 0;
  for (float f : v) {
    if (!(f >= -32768.0f && f <= 65535.0f)) return StepPacking::F32;  // range first: the cast below
    if (std::bit_cast<uint32_t>(float(int32_t(f))) != std::bit_cast<uint32_t>(f)) return StepPacking::F32;
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
  if (lo >= 0 && hi <= 255) return StepPacking::U8;
  if (hi <= 32767) return StepPacking::I16;
  if (lo >= 0) return StepPacking::U16;
  return StepPacking::F32;
}

template <typename T>
void send_packed(ChildWriter& w, StepPacking packing, const std::vector<float>& v) {
  std::vector<T> packed(v.begin(), v.end());
  const char head = char(packing);
  w.send(kStep, &head, 1, packed.data(), packed.size() * sizeof(T));
}

void send_step(ChildWriter& w, const std::vector<float>& v) {
  switch (packing_of(v)) {
    case StepPacking::U8:
      return send_packed<uint8_t>(w, StepPacking::U8, v);
    case StepPacking::I16:
      return send_packed<int16_t>(w, StepPacking::I16, v);
    case StepPacking::U16:
      return send_packed<uint16_t>(w, StepPacking::U16, v);
    case StepPacking::F32:
      break;
  }
  const char head = char(StepPacking::F32);
  w.send(kStep, &head, 1, v.data(), v.size() * sizeof(float));
}

enum class ErrorKind : uint8_t { File, Usage, Module, Unsupported, Memory, Other };

// A message or a listing's line, at most kMaxText bytes: a library's text may quote a string read from the
// file, of any length.
constexpr size_t kMaxText = 16 << 10;
std::string capped(const std::string& s) {
  return s.size() <= kMaxText ? s : s.substr(0, kMaxText) + " ... (" + std::to_string(s.size()) + " bytes)";
}

void send_error(ChildWriter& w, ErrorKind kind, const std::string& path, const std::string& what_in) {
  const std::string what = capped(what_in);
  std::string payload(1 + 4, '\0');
  payload[0] = char(kind);
  const uint32_t n = uint32_t(path.size());
  std::memcpy(payload.data() + 1, &n, 4);
  payload += path;
  payload += what;
  w.send(kError, payload);
}

// Runs `work` with every exception turned into an error message: the child's exceptions never escape.
template <typename Work>
void guarded(ChildWriter& w, Work&& work) {
  try {
    work();
    w.send(kDone, nullptr, 0);
  } catch (const FileError& e) {
    send_error(w, ErrorKind::File, e.file().string(), e.what());
  } catch (const UsageError& e) {
    send_error(w, ErrorKind::Usage, "", e.what());
  } catch (const ModuleError& e) {
    send_error(w, ErrorKind::Module, "", e.what());
  } catch (const UnsupportedError& e) {
    send_error(w, ErrorKind::Unsupported, "", e.what());
  } catch (const std::bad_alloc&) {
    send_error(w, ErrorKind::Memory, "", "");
  } catch (const std::exception& e) {
    send_error(w, ErrorKind::Other, "", e.what());
  }
}

Progress progress_sender(ChildWriter& w) {
  return [&w](std::string_view what, uint64_t done, uint64_t total) {
    std::string payload(16, '\0');
    std::memcpy(payload.data(), &done, 8);
    std::memcpy(payload.data() + 8, &total, 8);
    payload += what;
    w.send(kProgress, payload);
  };
}

// Reserves n floats in v with their pages mapped in one call: the hand-over's cost is mostly the page
// faults of its copy, one per 4 KiB page when the memory is first touched, and they cost about 14 times
// as much as populating the range at once on the virtual machines measured (docs/robustness.md).
void reserve_populated(std::vector<float>& v, size_t n) {
  v.reserve(n);
#ifdef MADV_POPULATE_WRITE
  const uintptr_t page = uintptr_t(sysconf(_SC_PAGESIZE));
  const uintptr_t begin = (uintptr_t(v.data()) + page - 1) / page * page;
  const uintptr_t end = (uintptr_t(v.data() + n)) / page * page;
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);  // a hint only
#endif
}

template <typename T>
void receive_packed(ParentReader& r, uint64_t bytes, std::vector<float>& s) {
  if (bytes % sizeof(T) != 0) throw std::runtime_error("an isolated reader sent a malformed step");
  reserve_populated(s, bytes / sizeof(T));
  if constexpr (std::is_same_v<T, float>) {
    s.resize(bytes / sizeof(T));
    r.read(s.data(), bytes);
  } else {
    std::vector<T> packed(bytes / sizeof(T));
    r.read(packed.data(), bytes);
    s.resize(packed.size());
    float* out = s.data();
    for (size_t i = 0; i < packed.size(); ++i) out[i] = float(packed[i]);  // vectorised, unlike assign()
  }
}

void receive_step(ParentReader& r, StepPacking packing, uint64_t bytes, std::vector<float>& s) {
  switch (packing) {
    case StepPacking::U8:
      return receive_packed<uint8_t>(r, bytes, s);
    case StepPacking::I16:
      return receive_packed<int16_t>(r, bytes, s);
    case StepPacking::U16:
      return receive_packed<uint16_t>(r, bytes, s);
    case StepPacking::F32:
      return receive_packed<float>(r, bytes, s);
  }
  throw std::runtime_error("an isolated reader sent a step of an unknown packing");
}

// The parent's side of the messages every call has in common; false for a message it does not know.
struct Receiver {
  Receiver(const LibraryCall& c, Progress p) : call(c), progress(std::move(p)) {}
  const LibraryCall& call;
  const Progress progress;
  bool done = false;
  std::optional<std::pair<ErrorKind, std::pair<std::string, std::string>>> error;

  bool common(ParentReader& r, char tag, uint64_t bytes) {
    if (tag == kProgress && bytes >= 16) {
      uint64_t n[2];
      r.read(n, 16);
      const std::string what = r.read_string(bytes - 16);
      report(progress, what, n[0], n[1]);
    } else if (tag == kError && bytes >= 5) {
      std::string payload = r.read_string(bytes);
      uint32_t n;
      std::memcpy(&n, payload.data() + 1, 4);
      if (n > payload.size() - 5) throw std::runtime_error("an isolated reader sent a malformed error");
      error = {ErrorKind(payload[0]), {payload.substr(5, n), payload.substr(5 + n)}};
    } else if (tag == kDone && bytes == 0) {
      done = true;
    } else {
      return false;
    }
    return true;
  }

  // Throws what the child threw, or describes how it ended without a result.
  void finish(const ChildEnding& end) const {
    if (error) {
      const auto& [kind, text] = *error;
      const auto& [path, what] = text;
      switch (kind) {
        case ErrorKind::File: {
          // FileError's what() is "path: problem"; the problem alone is rebuilt around the same path.
          const std::string prefix = path + ": ";
          throw FileError(path, what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
        }
        case ErrorKind::Usage:
          throw UsageError(what);
        case ErrorKind::Module:
          throw ModuleError(what);
        case ErrorKind::Unsupported:
          throw UnsupportedError(what);
        case ErrorKind::Memory:
          throw FileError(call.file, std::string("the ") + call.format + " library (" + call.library +
                                         ") needed more memory than the " + std::to_string(library_memory(call) >> 20) +
                                         " MiB it may use for this input (a damaged size field?); "
                                         "pvtc's --library-memory raises the limit");
        case ErrorKind::Other:
          throw std::runtime_error(what);
      }
    }
    if (done && end.exited && end.status == 0) return;
    throw FileError(call.file, std::string("the ") + call.format + " library (" + call.library +
                                   ") stopped on this file: " + end.describe());
  }
};

}  // namespace

uint64_t library_memory(const LibraryCall& call) {
  if (call.memory > 0) return call.memory;
  uint64_t bytes = 0;
  for (const auto& f : call.files) {
    std::error_code ec;
    // A Zarr store is a directory: its chunks are what the library reads.
    const uint64_t size = is_zarr_store(f) ? directory_bytes(f) : std::filesystem::file_size(f, ec);
    if (!ec) bytes += size;
  }
  return kLibraryMemoryBase + kLibraryMemoryPerByte * bytes;
}

Loaded read_isolated(const LibraryCall& call, const Progress& progress,
                     const std::function<Loaded(const Progress&)>& read) {
  if (!isolation_enabled()) return read(progress);
  Receiver rx(call, progress);
  Loaded out;
  const ChildEnding end = run_isolated(
      library_memory(call),
      [&](ChildWriter& w) {
        guarded(w, [&] {
          Loaded l = read(progress_sender(w));
          const LoadedHeader h{l.data.extent,
                               l.data.spacing,
                               l.data.source_type,
                               l.recorded_range.has_value(),
                               l.recorded_range.value_or(ValueRange{}),
                               l.file_fill,
                               l.data.steps.size()};
          w.send(kHeader, &h, sizeof h);
          for (auto& s : l.data.steps) {
            send_step(w, s);
            std::vector<float>().swap(s);  // the parent's copy grows as this one shrinks
          }
        });
      },
      [&](ParentReader& r) {
        char tag;
        uint64_t bytes;
        std::optional<LoadedHeader> header;
        while (r.next(tag, bytes)) {
          if (rx.common(r, tag, bytes)) continue;
          if (tag == kHeader && bytes == sizeof(LoadedHeader) && !header) {
            header.emplace();
            r.read(&*header, bytes);
            out.data.extent = header->extent;
            out.data.spacing = header->spacing;
            out.data.source_type = header->source_type;
            if (header->has_range) out.recorded_range = header->range;
            out.file_fill = header->file_fill;
            out.data.steps.reserve(header->steps);
          } else if (tag == kStep && header && out.data.steps.size() < header->steps && bytes >= 1) {
            StepPacking packing;
            r.read(&packing, 1);
            receive_step(r, packing, bytes - 1, out.data.steps.emplace_back());
          } else {
            throw std::runtime_error("an isolated reader sent an unexpected message");
          }
        }
      });
  rx.finish(end);
  return out;
}

namespace {

constexpr char kRead = 'R';  // a request: ReadRequest

struct ReadRequest {
  uint32_t t;
  uint64_t first, count;
};

// What identifies a file's contents at open: a file changed under the stream is opened again, so that its
// errors are those of reading it afresh (a whole read's).
struct FileStamp {
  dev_t dev;
  ino_t ino;
  off_t size;
  timespec mtime;
  bool operator==(const FileStamp& o) const {
    return dev == o.dev && ino == o.ino && size == o.size && mtime.tv_sec == o.mtime.tv_sec &&
           mtime.tv_nsec == o.mtime.tv_nsec;
  }
};

std::vector<FileStamp> stamps(const std::vector<std::filesystem::path>& files) {
  std::vector<FileStamp> out;
  for (const auto& f : files) {
    struct stat st {};
    if (::stat(f.c_str(), &st) != 0) st = {};
    out.push_back({st.st_dev, st.st_ino, st.st_size, st.st_mtim});
  }
  return out;
}

// One child for the stream: it opens the file once, sends the layout, then answers each read() with the
// voxels asked for until the reader closes its requests. The parent holds no library state. A read that
// fails (an error, or the child's ending) ends that child; the next read starts another, which opens the
// file again. docs/robustness.md, "Isolated parsers", has the cost.
class IsolatedSteps final : public StepReader {
 public:
  IsolatedSteps(const LibraryCall& call, std::function<std::unique_ptr<StepReader>()> open)
      : call_(call), open_(std::move(open)) {
    start();
  }
  ~IsolatedSteps() override {
    // The child ends at the end of its requests; a sanitizer's report from it is still judged (finish()).
    if (session_) try {
        session_->finish();
      } catch (...) {
        // The session's destructor kills and reaps it.
      }
  }
  const StepLayout& layout() const override { return layout_; }
  bool streams() const override { return true; }
  std::vector<std::filesystem::path> files() const override { return call_.files; }

  uint64_t read(uint32_t t, uint64_t first, std::span<float> out) override {
    if (!session_) start();
    const ReadRequest q{t, first, out.size()};
    session_->request(kRead, &q, sizeof q);
    uint64_t file_fill = 0;
    bool got = false;
    exchange([&](ParentReader& r, char tag, uint64_t bytes) {
      if (tag == kChunk && bytes == sizeof file_fill && !got) {
        r.read(&file_fill, bytes);
      } else if (tag == kStep && bytes >= 1 && !got) {
        StepPacking packing;
        r.read(&packing, 1);
        receive_step(r, packing, bytes - 1, values_);
        if (values_.size() != out.size()) throw std::runtime_error("an isolated reader sent a malformed step");
        got = true;
      } else {
        return false;
      }
      return true;
    });
    if (!got) throw std::runtime_error("an isolated reader sent no voxels");
    std::copy(values_.begin(), values_.end(), out.begin());
    return file_fill;
  }

 private:
  // The child's side: the layout, then the answers to the reads.
  void serve(ParentReader& requests, ChildWriter& w) const {
    std::unique_ptr<StepReader> reader;
    guarded(w, [&] {
      reader = open_();
      const StepLayout& l = reader->layout();
      const LayoutHeader out{l.extent,
                             l.spacing,
                             l.source_type,
                             l.steps,
                             l.recorded_range.has_value(),
                             l.metadata_range.has_value(),
                             l.recorded_range.value_or(ValueRange{}),
                             l.metadata_range.value_or(ValueRange{})};
      const std::string problem = capped(l.metadata_problem);
      w.send(kLayout, &out, sizeof out, problem.data(), problem.size());
    });
    if (!reader) return;
    std::vector<FileStamp> opened = stamps(call_.files);
    std::vector<float> values;
    char tag;
    uint64_t bytes;
    while (requests.next(tag, bytes)) {
      ReadRequest q{};
      if (tag != kRead || bytes != sizeof q) return;  // not from this program's parent
      requests.read(&q, sizeof q);
      guarded(w, [&] {
        if (std::vector<FileStamp> now = stamps(call_.files); now != opened) {
          reader = open_();
          opened = std::move(now);
        }
        values.resize(q.count);
        const uint64_t fill = reader->read(q.t, q.first, values);
        w.send(kChunk, &fill, sizeof fill);
        send_step(w, values);
      });
    }
  }

  // A child for the stream, and its layout.
  void start() {
    session_ = std::make_unique<IsolatedSession>(
        library_memory(call_), [this](ParentReader& requests, ChildWriter& w) { serve(requests, w); });
    std::optional<LayoutHeader> h;
    std::string problem;
    exchange([&](ParentReader& r, char tag, uint64_t bytes) {
      if (tag != kLayout || bytes < sizeof(LayoutHeader) || h) return false;
      r.read(&h.emplace(), sizeof(LayoutHeader));
      problem = r.read_string(bytes - sizeof(LayoutHeader));
      return true;
    });
    if (!h) throw std::runtime_error("an isolated reader sent no layout");
    layout_ = {h->extent, h->spacing, h->source_type, h->steps, std::nullopt, std::nullopt, problem};
    if (h->has_recorded) layout_.recorded_range = h->recorded;
    if (h->has_metadata) layout_.metadata_range = h->metadata;
  }

  // The replies to one request, to its end (kDone); `reply` takes the messages of this request's own.
  // An error, or the child's ending, is thrown as read_isolated() throws it, and ends the child.
  template <typename Reply>
  void exchange(Reply&& reply) {
    Receiver rx(call_, {});
    try {
      ParentReader& r = session_->replies();
      char tag;
      uint64_t bytes;
      while (!rx.done && !rx.error && r.next(tag, bytes)) {
        if (!rx.common(r, tag, bytes) && !reply(r, tag, bytes))
          throw std::runtime_error("an isolated reader sent an unexpected message");
      }
    } catch (const IsolatedStreamCut&) {
      // What it sent is incomplete; how it ended says why.
    } catch (...) {
      session_.reset();
      throw;
    }
    if (rx.done && !rx.error) return;
    const std::unique_ptr<IsolatedSession> ended = std::move(session_);
    rx.finish(rx.error ? ChildEnding{} : ended->finish());
  }

  LibraryCall call_;
  std::function<std::unique_ptr<StepReader>()> open_;
  StepLayout layout_;
  std::vector<float> values_;
  std::unique_ptr<IsolatedSession> session_;
};

}  // namespace

std::unique_ptr<StepReader> isolated_steps(const LibraryCall& call,
                                           const std::function<std::unique_ptr<StepReader>()>& open) {
  if (!isolation_enabled()) return open();
  return std::make_unique<IsolatedSteps>(call, open);
}

std::vector<std::string> list_isolated(const LibraryCall& call, const std::function<std::vector<std::string>()>& list) {
  if (!isolation_enabled()) return list();
  Receiver rx(call, {});
  std::vector<std::string> lines;
  const ChildEnding end = run_isolated(
      library_memory(call),
      [&](ChildWriter& w) {
        guarded(w, [&] {
          for (const std::string& line : list()) w.send(kLine, capped(line));
        });
      },
      [&](ParentReader& r) {
        char tag;
        uint64_t bytes;
        while (r.next(tag, bytes)) {
          if (rx.common(r, tag, bytes)) continue;
          if (tag != kLine) throw std::runtime_error("an isolated lister sent an unexpected message");
          lines.push_back(r.read_string(bytes));
        }
      });
  rx.finish(end);
  return lines;
}

}  // namespace pvtc::io
