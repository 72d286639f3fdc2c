// The exit statuses of every pvtc command, one enum (in the manner of idiff, but a usage error has its
// own status instead of sharing 1 with a warning).
#pragma once

namespace pvtc::cli {

enum ExitStatus : int {
  kOk = 0,            // success; comparisons and checks passed
  kWarning = 1,       // a comparison exceeded a warn threshold only
  kFailure = 2,       // a comparison, check or conformance case failed (checksum mismatch, fail threshold)
  kSizeMismatch = 3,  // two images or volumes to compare differ in size
  kFileError = 4,     // an input could not be read, was malformed or corrupt, or an output could not be written
  kUnsupported = 5,   // a needed feature is missing (no EGL display, GL version, extension, a module)
  kUsage = 64,        // bad command line (sysexits EX_USAGE)
  kInternal = 70,     // a bug: an unexpected exception (sysexits EX_SOFTWARE)
};

}  // namespace pvtc::cli
