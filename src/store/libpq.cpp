#include "src/store/libpq.h"

#include <dlfcn.h>

#include <string>

#include "src/model/error.h"

namespace foonkb::pg {
namespace {

// libpq's soname: its ABI has kept major version 5 since PostgreSQL 8.0.
constexpr const char* kLibrary = "libpq.so.5";

[[noreturn]] void cannot_load(const std::string& what) {
  const char* reason = dlerror();
  throw Error(ErrorKind::Failed, "cannot load " + what + ", PostgreSQL's client library, for a postgresql:// universe: " +
                                     (reason ? reason : "unknown reason") + " (install libpq5)");
}

Libpq load() {
  // Never closed: the process keeps the library to its end, as it would a linked one.
  void* library = dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL);
  if (!library) cannot_load(kLibrary);
  Libpq functions;
#define FOONKB_LIBPQ_RESOLVE(name)                                                    \
  functions.name = reinterpret_cast<decltype(&::name)>(dlsym(library, #name));        \
  if (!functions.name) cannot_load(std::string(kLibrary) + "'s " #name);
  FOONKB_LIBPQ_FUNCTIONS(FOONKB_LIBPQ_RESOLVE)
#undef FOONKB_LIBPQ_RESOLVE
  return functions;
}

}  // namespace

const Libpq& libpq() {
  static const Libpq functions = load();
  return functions;
}

}  // namespace foonkb::pg
