// Running code that may take the process down (a third-party parser that asserts, dereferences garbage
// or allocates whatever a damaged header claims) in a forked child, so that an abort, a crash or an
// exhausted memory budget becomes an ending the caller can describe instead of the end of the program
// (or of a Python interpreter). The child hands its results back as framed messages on a pipe; what it
// prints (stdout and stderr) is kept for the caller's error message instead of reaching the terminal.
// docs/robustness.md ("Isolated parsers") says what runs here and what it costs.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pvtc {

// The child's end: each send() is one message of a one-byte tag and its payload.
class ChildWriter {
 public:
  explicit ChildWriter(int fd) : fd_(fd) {}
  void send(char tag, const void* data, uint64_t bytes) { send(tag, nullptr, 0, data, bytes); }
  void send(char tag, std::string_view text) { send(tag, text.data(), text.size()); }
  // One message whose payload is `head` followed by `data`.
  void send(char tag, const void* head, uint64_t head_bytes, const void* data, uint64_t bytes);

 private:
  int fd_;
};

// The stream ended inside a message (the child killed while sending).
struct IsolatedStreamCut : std::runtime_error {
  IsolatedStreamCut() : std::runtime_error("an isolated child ended in the middle of a message") {}
};

// The parent's end (and, for an IsolatedSession, the child's end of its requests).
class ParentReader {
 public:
  explicit ParentReader(int fd) : fd_(fd) {}
  // The next message's tag and payload size; false at the end of the stream (the child has ended).
  bool next(char& tag, uint64_t& bytes);
  // Reads `bytes` of the current payload (callers read exactly the size next() gave, in any pieces);
  // throws IsolatedStreamCut where the stream ends first.
  void read(void* into, uint64_t bytes);
  std::string read_string(uint64_t bytes);

 private:
  int fd_;
};

struct ChildEnding {
  bool exited = false;  // ended by exit (status below); otherwise killed by signal `status`
  int status = 0;
  std::string output;  // the end of what the child printed, lines joined by "; "
  // "exit status 3", "SIGABRT (Aborted)"; with the output, when there is any, after ": ".
  std::string describe() const;
};

// A child that stays for a stream of requests (run_isolated's child, with a second channel): `child`
// reads the parent's requests from `requests` until the parent closes them (next() is then false) and
// answers on `replies`. The same limit, output capture and endings as run_isolated. Destroying the
// session kills and reaps a child still running; no session's pipes reach another's child.
class IsolatedSession {
 public:
  IsolatedSession(uint64_t memory_bytes,
                  const std::function<void(ParentReader& requests, ChildWriter& replies)>& child);
  ~IsolatedSession();
  IsolatedSession(const IsolatedSession&) = delete;
  IsolatedSession& operator=(const IsolatedSession&) = delete;
  // One request of a tag and its payload. A child that has gone is seen in its replies, which end.
  void request(char tag, const void* data, uint64_t bytes);
  ParentReader& replies() { return replies_; }
  // Closes the requests, reads what the child still sends, reaps it: how it ended.
  ChildEnding finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
  ParentReader replies_{-1};
};

// Runs `child` in a forked copy of this process (one thread: the caller's) while `parent` reads its
// messages; returns how the child ended once `parent` has returned and the child has been reaped. The
// child's address space may grow `memory_bytes` beyond its size at the fork (0: no limit; none either
// where this process already has a hard address-space limit, which then bounds it). `child` must catch
// its own exceptions: one that escapes ends the child with exit status 125. A stream that ends inside a
// message (the child killed while sending) ends `parent` there, and the ending says why. If `parent`
// throws, the child is killed and reaped before the exception propagates.
ChildEnding run_isolated(uint64_t memory_bytes, const std::function<void(ChildWriter&)>& child,
                         const std::function<void(ParentReader&)>& parent);

// In a child of run_isolated with a memory limit: lets it grow by `bytes` more, for memory that the
// caller has checked the input really needs (a size validated against the file's length). Elsewhere a
// no-op.
void expect_memory(uint64_t bytes);

// Whether callers should isolate (default yes). PVTC_ISOLATE=0 in the environment turns it off, to
// debug a parser in-process; set_isolation(false) too (the fuzz targets, whose coverage must see inside
// the libraries).
bool isolation_enabled();
void set_isolation(bool on);

}  // namespace pvtc
