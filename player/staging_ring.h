// The bounded ring between the loader threads and the GL thread. Loads are numbered 0, 1, 2, ... in the
// order the GL thread needs them; load n lives in slot n mod `slots`. Any number of loaders fill loads
// out of order, the GL thread takes them in order, so at most `slots` decoded groups exist at once,
// whatever the number of steps. close() wakes every waiter (the player stopping, or an error).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <span>
#include <vector>

namespace pvtc::player {

// One loaded group: its payload, or the error that loading it raised. The payload's bytes lie at
// payload_at in the buffer (not at 0 after a direct read of whole aligned blocks).
struct StagedGroup {
  uint32_t group = 0;
  std::vector<uint8_t> payload;
  uint64_t payload_at = 0, payload_size = 0;
  std::exception_ptr error;
  double read_ms = 0, decompress_ms = 0;

  std::span<const uint8_t> bytes() const { return std::span<const uint8_t>(payload).subspan(payload_at, payload_size); }
};

class StagingRing {
 public:
  // The first load handed over is `first` (a player restarting its loaders at a later position).
  explicit StagingRing(uint32_t slots, uint64_t first = 0);
  uint32_t slots() const { return uint32_t(slots_.size()); }

  // Loader: waits until load n's slot is free (load n − slots released). False once closed.
  bool acquire(uint64_t n);
  void publish(uint64_t n, StagedGroup g);
  // GL thread: waits for load n (n = the previous take + 1) and moves it out; the slot stays occupied
  // until release(n). Returns false once closed with n not yet published.
  bool take(uint64_t n, StagedGroup& out);
  void release(uint64_t n);
  void close();
  // After close() and once no loader can publish any more: frees every payload still staged (taken or
  // not) and returns their capacity in bytes, so the caller can account for them.
  uint64_t drop_all();
  // The most slots that were occupied (acquired and not yet released) at once.
  uint32_t high_water() const;

 private:
  struct Slot {
    bool ready = false;
    StagedGroup group;
  };
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::vector<Slot> slots_;
  uint64_t released_ = 0;      // loads 0 .. released_-1 are done with
  uint64_t acquired_max_ = 0;  // one past the highest load acquired
  uint32_t high_water_ = 0;
  bool closed_ = false;
};

}  // namespace pvtc::player
