// process_time: the wall-clock and CPU time of one process, for bench/oneshot.sh.
//
//   process_time OUT_FILE COMMAND [ARGS...]
//
// Starts COMMAND with posix_spawnp (standard input, output and error inherited), waits for it with wait4 and
// writes "WALL CPU" in seconds to OUT_FILE: the time from just before the spawn to the child's exit, and the
// child's user + system CPU time (its threads included). Exits with the child's status (128 + the signal for
// a signalled child).
//
// Why not the shell and GNU time, as before: their fork and time(1)'s own process add about 4 ms to every run
// on the project's VM, where page-table work is slow (an empty C program: 1.5 ms by this tool, 5.6 ms by
// bash's $EPOCHREALTIME around /usr/bin/time; a 22 ms `pvtc render`, 3.9 ms more). posix_spawn's vfork-like
// clone copies no page tables, and the clock starts in the parent just before it. For a 250 ms process the
// difference is 1.5 %; for the 20 ms one-shot reference frame it was a sixth of what was measured.
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

extern char** environ;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: process_time OUT_FILE COMMAND [ARGS...]\n");
    return 64;
  }
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (const int e = posix_spawnp(&pid, argv[2], nullptr, nullptr, argv + 2, environ); e != 0) {
    std::fprintf(stderr, "process_time: cannot start %s: %s\n", argv[2], std::strerror(e));
    return 127;
  }
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0)
    if (errno != EINTR) {
      std::fprintf(stderr, "process_time: wait4: %s\n", std::strerror(errno));
      return 70;
    }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto seconds = [](const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; };
  std::FILE* out = std::fopen(argv[1], "w");
  if (!out || std::fprintf(out, "%.6f %.6f\n", wall, seconds(usage.ru_utime) + seconds(usage.ru_stime)) < 0 ||
      std::fclose(out) != 0) {
    std::fprintf(stderr, "process_time: cannot write %s: %s\n", argv[1], std::strerror(errno));
    return 70;
  }
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 70;
}
