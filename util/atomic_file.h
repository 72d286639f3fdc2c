// Writes a file so that the real name only ever holds a complete file: the bytes go to a temporary
// name in the same directory, are fsync'ed, and then renamed over the target (SPEC §5). If the writer
// is destroyed without commit(), or anything fails, the temporary is removed and an earlier file of
// the target name is left untouched. The temporary is ".NAME.tmp-HOST-PID-XXXXXX": a writer killed before it
// could remove its own leaves it behind, and the next AtomicFile of the same target on the same host removes
// those whose PID no longer runs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace pvtc {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::span<const uint8_t> bytes);
  void write(const void* data, size_t size) { write({static_cast<const uint8_t*>(data), size}); }
  // Overwrites bytes already written (e.g. a header patched after the payloads are known).
  void pwrite(uint64_t offset, std::span<const uint8_t> bytes);
  uint64_t size() const { return size_; }
  // fsync, rename over the target, fsync the directory. After this the writer is closed.
  void commit();

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temp_; }

 private:
  void fail(const std::string& what);
  std::filesystem::path target_;
  std::filesystem::path temp_;
  int fd_ = -1;
  uint64_t size_ = 0;
};

// Convenience for small outputs: the whole content at once.
void write_file_atomic(const std::filesystem::path& target, std::span<const uint8_t> bytes);

// A directory written as a whole (a golden set): its files go into a temporary directory beside the target,
// ".NAME.tmp-HOST-PID-XXXXXX", and commit() puts that in the target's place with one rename (exchanged with
// an earlier directory of the name, which is then removed; renameat2 RENAME_EXCHANGE, or two renames where
// the file system lacks it). Destroyed without commit(), the temporary is removed and the earlier directory
// is untouched; a writer killed before that leaves it, and the next AtomicDirectory of the same target on
// this host removes those whose PID no longer runs, as AtomicFile does.
class AtomicDirectory {
 public:
  explicit AtomicDirectory(std::filesystem::path target);
  ~AtomicDirectory();
  AtomicDirectory(const AtomicDirectory&) = delete;
  AtomicDirectory& operator=(const AtomicDirectory&) = delete;

  const std::filesystem::path& path() const { return temp_; }  // where to write, until commit()
  const std::filesystem::path& target() const { return target_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool open_ = false;
};

}  // namespace pvtc
