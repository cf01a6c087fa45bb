#include "widgets/RuntimeDirectory.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace dm {

bool isUsableRuntimeDirectory(const std::string& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return false;
  return S_ISDIR(st.st_mode) && st.st_uid == ::geteuid() && (st.st_mode & 0777) == 0700;
}

namespace {

//! \p path as our private directory: made with 0700, or an existing real directory (not a symlink) of
//! ours, whose mode is then set to 0700.
bool makePrivateDirectory(const std::string& path) {
  if (::mkdir(path.c_str(), 0700) != 0) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::geteuid()) return false;
  }
  if (::chmod(path.c_str(), 0700) != 0) return false;  // also undoes a umask that removed owner bits
  return isUsableRuntimeDirectory(path);
}

}  // namespace

std::string ensureRuntimeDirectory() {
  if (const char* current = std::getenv("XDG_RUNTIME_DIR"); current && isUsableRuntimeDirectory(current))
    return current;
  const char* tmp = std::getenv("TMPDIR");
  std::string base = tmp && *tmp ? tmp : "/tmp";
  while (base.size() > 1 && base.back() == '/') base.pop_back();
  std::string dir = base + "/deltamatch-runtime-" + std::to_string(::geteuid());
  if (!makePrivateDirectory(dir)) {
    std::string pattern = base + "/deltamatch-runtime-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (::mkdtemp(name.data()) == nullptr) return {};
    dir = name.data();
  }
  if (::setenv("XDG_RUNTIME_DIR", dir.c_str(), 1) != 0) return {};
  return dir;
}

}  // namespace dm
