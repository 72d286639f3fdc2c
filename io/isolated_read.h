// The format libraries that cannot be guarded from outside parse in a child process (util/isolated.h):
// GDCM and OpenVDB are built with their assertions on, netCDF-C and HDF5 call abort and exit, and all
// four were seen crashing or allocating what a damaged header claims. A library that stops then ends with
// a FileError naming the file and what the library did, never with the process (or a Python
// interpreter). The voxels, progress and errors come back through a pipe; the errors keep their kinds
// (FileError, UsageError, ...), so exit statuses are those of an in-process read.
// teem (NRRD) and libnifti parse in-process: their headers are validated before they allocate, neither
// calls abort or asserts on its read path, and NRRD is the main path's format, whose hand-over would cost
// more than its read. docs/robustness.md, "Hostile input to the importers", has the evidence and the cost.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/readers.h"

namespace pvtc::io {

// One call into a format library.
struct LibraryCall {
  const char* format;                        // "DICOM", in messages
  const char* library;                       // "GDCM"
  std::filesystem::path file;                // the input as the user named it, named in errors
  std::vector<std::filesystem::path> files;  // what the library reads (their sizes set the memory limit)
  uint64_t memory = 0;                       // LoadOptions::library_memory
};

// The memory a library's parse may use beyond the process's size: `memory` where set, else
// kLibraryMemoryBase plus kLibraryMemoryPerByte times the input files' size; a reader adds what it has
// validated the data need (util/isolated.h expect_memory()).
inline constexpr uint64_t kLibraryMemoryBase = uint64_t(256) << 20;
inline constexpr uint64_t kLibraryMemoryPerByte = 16;
uint64_t library_memory(const LibraryCall& call);

// `read` in a child process (or here, where isolation is off); its progress is reported through `progress`.
Loaded read_isolated(const LibraryCall& call, const Progress& progress,
                     const std::function<Loaded(const Progress&)>& read);

// A step reader whose library runs in a child process: `open` (which must give the same reader each time
// it runs) runs once in a child that sends the layout and then answers every read() with the voxels asked
// for, until the reader is destroyed; the parent holds no library state. Errors and endings are those of
// read_isolated(); a read that fails ends the child, and the next read starts another. Where isolation is
// off, `open`'s reader itself.
std::unique_ptr<StepReader> isolated_steps(const LibraryCall& call,
                                           const std::function<std::unique_ptr<StepReader>()>& open);

// `list` (pvtc import --list) the same way.
std::vector<std::string> list_isolated(const LibraryCall& call, const std::function<std::vector<std::string>()>& list);

}  // namespace pvtc::io
