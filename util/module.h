// Modules: parts of the program that need a large library (OpenImageIO, OpenVDB, GDCM, netCDF/HDF5, teem,
// NIfTI) built as shared objects of their own and loaded the first time a command needs one.
//
// Why: a process that links all of them spends most of a one-shot `pvtc render` in the dynamic loader before
// main() (measured: docs/architecture.md, "Modules"; docs/bench-oneshot.md). Loaded on demand, a command pays
// only for the libraries of the files it really reads or writes, and a machine without, say, OpenVDB still
// runs everything but the OpenVDB importer.
//
// A module is found as libpvtc_module_NAME.so in, in order: the directories of $PVTC_MODULE_PATH
// (colon-separated), LIBDIR/pvtc beside the running program's bin/ (an installed pvtc finds its own, wherever
// its prefix went; a program in the build tree has none there), the build tree's modules/ directory, and the
// configured prefix's LIBDIR/pvtc. It exports one
// C function, pvtc_module_NAME(build_id), that returns its table of functions (a struct the caller and the
// module share through a header) when `build_id` is its own (module_build_id), and null otherwise: a module of
// another build is skipped, never called. A program may also link a module in (tests, fuzz targets); it registers
// itself at start-up and is used without dlopen.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "util/error.h"

namespace pvtc {

// The build a module must come from. Modules share C++ types with the program (std::vector,
// std::filesystem::path, the project's structs), so both must be compiled from the same sources with the same
// compiler and options: the id is made when the build tree is first configured (util/CMakeLists.txt) and
// compiled into pvtc::util, whose copy in a module is the module's own. The version and compiler alone, the
// check before, let through a module of another tree built with other options or other sources.
const char* module_build_id();

using ModuleEntry = const void* (*)(const char* abi);

// A module that could not be found or loaded; the message names the module, the places looked in and
// what the dynamic loader said. A missing feature to the CLI (exit 5).
class ModuleError : public UnsupportedError {
 public:
  using UnsupportedError::UnsupportedError;
};

// The directories searched, in order.
std::vector<std::filesystem::path> module_search_path();

// The table of module `name` (loaded once per process and kept: the pointers it hands out stay valid).
// `purpose` says what needed it, for the error message ("reading OpenVDB files"). Throws ModuleError.
const void* load_module(const std::string& name, const std::string& purpose);

template <typename Api>
const Api& module_api(const std::string& name, const std::string& purpose) {
  return *static_cast<const Api*>(load_module(name, purpose));
}

// Where module `name` was loaded from ("built in" for a linked-in one); empty if it is not loaded.
std::string module_origin(const std::string& name);

// For PVTC_MODULE below: registers a linked-in module's entry before main().
struct BuiltinModule {
  BuiltinModule(const char* name, ModuleEntry entry);
};

}  // namespace pvtc

// Defines module NAME's entry, returning `table` (a static object of the module's API struct). Compiled
// with PVTC_MODULE_BUILTIN (the module linked into a program), it registers the entry instead of exporting it.
#define PVTC_MODULE_RETURN_IF_ABI(table)                                                                           \
  return std::string_view(abi) == std::string_view(::pvtc::module_build_id()) ? static_cast<const void*>(&(table)) \
                                                                              : nullptr
#ifdef PVTC_MODULE_BUILTIN
#define PVTC_MODULE(NAME, table)                                                                   \
  namespace {                                                                                      \
  const void* pvtc_builtin_module_entry(const char* abi) { PVTC_MODULE_RETURN_IF_ABI(table); }     \
  const ::pvtc::BuiltinModule pvtc_builtin_module_registration(#NAME, &pvtc_builtin_module_entry); \
  }
#else
#define PVTC_MODULE(NAME, table)                                                                      \
  extern "C" __attribute__((visibility("default"))) const void* pvtc_module_##NAME(const char* abi) { \
    PVTC_MODULE_RETURN_IF_ABI(table);                                                                 \
  }
#endif
