#include "util/module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <map>
#include <mutex>
#include <system_error>

namespace pvtc {

namespace fs = std::filesystem;

namespace {

struct Loaded {
  const void* table = nullptr;
  std::string origin;
};

struct Registry {
  std::mutex mutex;
  std::map<std::string, ModuleEntry> builtin;
  std::map<std::string, Loaded> loaded;
};

// Built on first use: BuiltinModule registrations run before main() in any order.
Registry& registry() {
  static Registry r;
  return r;
}

void add_split(std::vector<fs::path>& out, const char* list) {
  if (!list) return;
  std::string s(list);
  size_t start = 0;
  while (start <= s.size()) {
    const size_t end = std::min(s.find(':', start), s.size());
    if (end > start) out.emplace_back(s.substr(start, end - start));
    start = end + 1;
  }
}

}  // namespace

BuiltinModule::BuiltinModule(const char* name, ModuleEntry entry) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  r.builtin[name] = entry;
}

std::vector<fs::path> module_search_path() {
  std::vector<fs::path> dirs;
  add_split(dirs, std::getenv("PVTC_MODULE_PATH"));
#ifdef PVTC_INSTALL_MODULE_SUBDIR
  // An installed program's own modules, also where its prefix was moved: PREFIX/bin/pvtc, PREFIX/lib/pvtc.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / PVTC_INSTALL_MODULE_SUBDIR);
#endif
#ifdef PVTC_BUILD_MODULE_DIR
  dirs.emplace_back(PVTC_BUILD_MODULE_DIR);
#endif
#ifdef PVTC_INSTALL_MODULE_DIR
  dirs.emplace_back(PVTC_INSTALL_MODULE_DIR);
#endif
  return dirs;
}

const void* load_module(const std::string& name, const std::string& purpose) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  if (auto it = r.loaded.find(name); it != r.loaded.end()) return it->second.table;

  if (auto it = r.builtin.find(name); it != r.builtin.end()) {
    const void* table = it->second(module_build_id());
    if (!table) throw ModuleError("the built-in module '" + name + "' comes from another build");
    r.loaded[name] = {table, "built in"};
    return table;
  }

  const std::string file = "libpvtc_module_" + name + ".so";
  const std::string symbol = "pvtc_module_" + name;
  std::string tried;
  for (const fs::path& dir : module_search_path()) {
    const fs::path path = dir / file;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      tried += "\n  " + path.string() + ": not there";
      continue;
    }
    // RTLD_LOCAL: the module's symbols (its own copies of the project's static libraries among them) stay
    // its own. RTLD_NOW: a missing library or symbol is reported here, not at the first call.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      tried += "\n  " + path.string() + ": " + (why ? why : "dlopen failed");
      continue;
    }
    auto entry = reinterpret_cast<ModuleEntry>(dlsym(handle, symbol.c_str()));
    const void* table = entry ? entry(module_build_id()) : nullptr;
    if (!table) {
      tried += "\n  " + path.string() +
               (entry ? ": from another build (its build id differs)" : ": has no " + symbol + "()");
      dlclose(handle);
      continue;
    }
    // Never closed: the module's functions and tables are used until the process ends.
    r.loaded[name] = {table, path.string()};
    return table;
  }
  throw ModuleError(purpose + " needs the module " + file + ", which could not be loaded (set PVTC_MODULE_PATH to " +
                    "the directory that holds it); looked in:" + (tried.empty() ? std::string(" nowhere") : tried));
}

std::string module_origin(const std::string& name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  auto it = r.loaded.find(name);
  return it == r.loaded.end() ? std::string() : it->second.origin;
}

}  // namespace pvtc
