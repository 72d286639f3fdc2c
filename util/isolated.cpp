#include "util/isolated.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <system_error>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/common_interface_defs.h>
#endif

namespace pvtc {

namespace {

// The child's hard address-space limit: a value no one sets by hand, so that expect_memory() can tell a
// limited child of run_isolated from any other process (a fork shares no variable with the module that
// calls it, which links its own copy of this file; the kernel's limits are shared state).
constexpr rlim_t kIsolatedHardLimit = RLIM_INFINITY - 1;

// How much of the child's output an error message carries.
constexpr size_t kOutputTail = 1500;

std::atomic<bool>& isolation_switch() {
  static std::atomic<bool> on = [] {
    const char* e = std::getenv("PVTC_ISOLATE");
    return !(e && std::strcmp(e, "0") == 0);
  }();
  return on;
}

[[noreturn]] void system_failure(const char* what) { throw std::system_error(errno, std::generic_category(), what); }

void write_all(int fd, const void* data, uint64_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::write(fd, p, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(124);  // the parent has gone: nothing is left to report to
    p += n;
    bytes -= uint64_t(n);
  }
}

// False at a clean end of stream before the first byte; throws if the stream ends inside `bytes`.
bool read_all(int fd, void* into, uint64_t bytes) {
  char* p = static_cast<char*>(into);
  uint64_t got = 0;
  while (got < bytes) {
    const ssize_t n = ::read(fd, p + got, bytes - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) system_failure("reading from an isolated child");
    if (n == 0) {
      if (got == 0) return false;
      throw IsolatedStreamCut();
    }
    got += uint64_t(n);
  }
  return true;
}

uint64_t address_space_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  unsigned long pages = 0;
  if (f) {
    if (std::fscanf(f, "%lu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return uint64_t(pages) * uint64_t(sysconf(_SC_PAGESIZE));
}

// In the child, before `child` runs: its own output, no core file, the memory limit.
void enter_child(int output_fd, uint64_t memory_bytes) {
  ::dup2(output_fd, STDOUT_FILENO);
  ::dup2(output_fd, STDERR_FILENO);
  ::close(output_fd);
#if defined(__SANITIZE_ADDRESS__)
  // The child's sanitizer reports into its output, not a log_path file: the parent judges them
  // (abort_on_sanitizer_report), so that the limit's intended allocation failures are not findings.
  __sanitizer_set_report_path("stderr");
#endif
  rlimit none{0, 0};
  ::setrlimit(RLIMIT_CORE, &none);  // an abort here is reported, not dumped into the user's folder
  // The signals end the child as they would a plain program: a crash handler the parent installed (a test
  // framework's, Python's faulthandler) must not run in, or report for, the copy.
  for (int s : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGPIPE, SIGINT, SIGTERM}) std::signal(s, SIG_DFL);
  rlimit as{};
  if (memory_bytes > 0 && ::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_max == RLIM_INFINITY) {
    const uint64_t now = address_space_bytes();
    const rlim_t limit = memory_bytes > kIsolatedHardLimit - now ? kIsolatedHardLimit : rlim_t(now + memory_bytes);
    as.rlim_cur = std::min(as.rlim_cur, limit);  // a soft limit already set stays in force
    as.rlim_max = kIsolatedHardLimit;
    ::setrlimit(RLIMIT_AS, &as);
  }
}

std::string output_tail(int fd) {
  const off_t size = ::lseek(fd, 0, SEEK_END);
  if (size <= 0) return {};
  const off_t from = size > off_t(kOutputTail) ? size - off_t(kOutputTail) : 0;
  std::string s(size_t(size - from), '\0');
  if (::pread(fd, s.data(), s.size(), from) != ssize_t(s.size())) return {};
  std::string out;
  for (char c : s) {
    if (c == '\n') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else if (c != '\r') {
      out += c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return from > 0 ? "..." + out : out;
}

// A sanitizer build: a sanitizer's report from the child is a finding of the build, not an ending to
// describe, so the parent prints it and aborts as the child would have in-process. Allocation failures are
// the exception: the memory limit makes them on purpose (AddressSanitizer's allocator ends the process
// where malloc would return null).
void abort_on_sanitizer_report([[maybe_unused]] int fd) {
#if defined(__SANITIZE_ADDRESS__)
  const off_t size = ::lseek(fd, 0, SEEK_END);
  if (size <= 0) return;
  std::string all(size_t(std::min<off_t>(size, off_t(1) << 20)), '\0');
  if (::pread(fd, all.data(), all.size(), 0) != ssize_t(all.size())) return;
  const auto has = [&](const char* s) { return all.find(s) != std::string::npos; };
  const bool report = has("ERROR: AddressSanitizer") || has("ERROR: LeakSanitizer") || has("runtime error:");
  const bool memory = has("allocation-size-too-big") || has("out-of-memory") || has("out of memory") ||
                      has("requested allocation size");
  if (report && !memory) {
    std::fprintf(stderr, "an isolated child's sanitizer report:\n%s\n", all.c_str());
    std::abort();
  }
#endif
}

// Owns the child until it is reaped: a parent that throws kills it first.
struct Child {
  pid_t pid = -1;
  int wait_status = 0;
  void reap() {
    while (pid > 0 && ::waitpid(pid, &wait_status, 0) < 0) {
      if (errno != EINTR) system_failure("waiting for an isolated child");
    }
    pid = -1;
  }
  ~Child() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      reap();
    }
  }
};

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
  void close() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

}  // namespace

void ChildWriter::send(char tag, const void* head, uint64_t head_bytes, const void* data, uint64_t bytes) {
  char frame[9];
  frame[0] = tag;
  const uint64_t total = head_bytes + bytes;
  std::memcpy(frame + 1, &total, 8);
  write_all(fd_, frame, sizeof frame);
  if (head_bytes > 0) write_all(fd_, head, head_bytes);
  if (bytes > 0) write_all(fd_, data, bytes);
}

bool ParentReader::next(char& tag, uint64_t& bytes) {
  char head[9];
  if (!read_all(fd_, head, sizeof head)) return false;
  tag = head[0];
  std::memcpy(&bytes, head + 1, 8);
  return true;
}

void ParentReader::read(void* into, uint64_t bytes) {
  if (bytes > 0 && !read_all(fd_, into, bytes)) throw IsolatedStreamCut();
}

std::string ParentReader::read_string(uint64_t bytes) {
  if (bytes > (uint64_t(1) << 24)) throw std::runtime_error("an isolated child sent an oversized text");
  std::string s(size_t(bytes), '\0');
  read(s.data(), bytes);
  return s;
}

std::string ChildEnding::describe() const {
  std::string s;
  if (exited) {
    s = "exit status " + std::to_string(status);
  } else {
    const char* name = sigabbrev_np(status);
    const char* text = strsignal(status);
    s = (name ? "SIG" + std::string(name) : "signal " + std::to_string(status)) +
        (text ? " (" + std::string(text) + ")" : "");
  }
  return output.empty() ? s : s + ": " + output;
}

namespace {

// The parent's ends of every live session's channels, and its output file. A child forked for one
// session closes the others': holding another's requests open, it would keep that child from ever seeing
// their end, and holding another's replies, a parent from seeing its child's. Forks take the lock, so none
// sees a half-made set.
std::mutex& fork_lock() {
  static std::mutex m;
  return m;
}
std::vector<int>& session_fds() {
  static std::vector<int> fds;
  return fds;
}

void close_session_fd(Fd& f) {
  if (f.fd < 0) return;
  std::lock_guard lock(fork_lock());
  auto& fds = session_fds();
  fds.erase(std::remove(fds.begin(), fds.end(), f.fd), fds.end());
  f.close();
}

// False where the child has gone (its end is closed).
bool send_all(int fd, const void* data, uint64_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::send(fd, p, bytes, MSG_NOSIGNAL);  // no SIGPIPE for a child that has gone
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EPIPE || errno == ECONNRESET)) return false;
    if (n <= 0) system_failure("writing to an isolated child");
    p += n;
    bytes -= uint64_t(n);
  }
  return true;
}

}  // namespace

struct IsolatedSession::State {
  Child child;  // declared first: killed and reaped after the channels close
  Fd replies, requests, output;
};

IsolatedSession::IsolatedSession(uint64_t memory_bytes,
                                 const std::function<void(ParentReader& requests, ChildWriter& replies)>& child)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  std::lock_guard lock(fork_lock());
  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0) system_failure("creating a pipe for an isolated child");
  s.replies.fd = p[0];
  Fd to_parent{p[1]};
  ::fcntl(p[1], F_SETPIPE_SZ, 1 << 20);  // fewer turns between the two for a large hand-over (a hint)
  // A socket, not a pipe: send() can be told not to raise SIGPIPE in the parent when the child has gone.
  int q[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, q) != 0)
    system_failure("creating the request channel of an isolated child");
  s.requests.fd = q[0];
  Fd from_parent{q[1]};
  s.output.fd = ::memfd_create("pvtc-isolated-output", MFD_CLOEXEC);
  if (s.output.fd < 0) system_failure("creating the output file of an isolated child");
  std::fflush(nullptr);  // nothing buffered here is written twice
  s.child.pid = ::fork();
  if (s.child.pid < 0) system_failure("starting an isolated child");
  if (s.child.pid == 0) {
    for (int fd : session_fds()) ::close(fd);
    s.replies.close();
    s.requests.close();
    enter_child(s.output.fd, memory_bytes);
    s.output.fd = -1;
    int status = 0;
    try {
      ParentReader r(from_parent.fd);
      ChildWriter w(to_parent.fd);
      child(r, w);
    } catch (...) {
      status = 125;
    }
    _exit(status);  // no atexit handlers, no flushing of the parent's buffers, no destructors of its objects
  }
  session_fds().push_back(s.replies.fd);
  session_fds().push_back(s.requests.fd);
  session_fds().push_back(s.output.fd);
  replies_ = ParentReader(s.replies.fd);
}

IsolatedSession::~IsolatedSession() {
  close_session_fd(state_->requests);
  close_session_fd(state_->replies);
  close_session_fd(state_->output);
}

void IsolatedSession::request(char tag, const void* data, uint64_t bytes) {
  char frame[9];
  frame[0] = tag;
  std::memcpy(frame + 1, &bytes, 8);
  const int fd = state_->requests.fd;
  if (fd >= 0 && send_all(fd, frame, sizeof frame) && bytes > 0) send_all(fd, data, bytes);
}

ChildEnding IsolatedSession::finish() {
  State& s = *state_;
  close_session_fd(s.requests);
  // Whatever the parent left unread, so that a child still writing is not blocked on a full pipe.
  for (char buffer[4096]; s.replies.fd >= 0;) {
    const ssize_t n = ::read(s.replies.fd, buffer, sizeof buffer);
    if (n == 0 || (n < 0 && errno != EINTR)) break;
  }
  close_session_fd(s.replies);
  s.child.reap();
  ChildEnding end;
  end.exited = WIFEXITED(s.child.wait_status);
  end.status = end.exited ? WEXITSTATUS(s.child.wait_status) : WTERMSIG(s.child.wait_status);
  abort_on_sanitizer_report(s.output.fd);
  end.output = output_tail(s.output.fd);
  return end;
}

ChildEnding run_isolated(uint64_t memory_bytes, const std::function<void(ChildWriter&)>& child,
                         const std::function<void(ParentReader&)>& parent) {
  IsolatedSession session(memory_bytes, [&](ParentReader&, ChildWriter& w) { child(w); });
  try {
    parent(session.replies());
  } catch (const IsolatedStreamCut&) {
    // What it sent is incomplete; how it ended says why.
  }
  return session.finish();
}

void expect_memory(uint64_t bytes) {
  rlimit as{};
  if (::getrlimit(RLIMIT_AS, &as) != 0 || as.rlim_max != kIsolatedHardLimit) return;
  as.rlim_cur = bytes > as.rlim_max - as.rlim_cur ? as.rlim_max : as.rlim_cur + bytes;
  ::setrlimit(RLIMIT_AS, &as);
}

bool isolation_enabled() { return isolation_switch().load(); }
void set_isolation(bool on) { isolation_switch().store(on); }

}  // namespace pvtc
