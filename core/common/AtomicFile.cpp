#include "common/AtomicFile.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

namespace dm {

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path target(path);
  // A symbolic link is followed: the rename replaces the file it points to, not the link itself.
  if (fs::is_symlink(fs::symlink_status(target, ec))) {
    const fs::path real = fs::canonical(target, ec);
    if (!ec) target = real;
  }
  // A device, pipe or socket (--out /dev/stdout) cannot be replaced, and renaming over it replaced the
  // device node itself (found with --out /dev/stdout as root): it is written straight to.
  const fs::file_status status = fs::status(target, ec);
  if (!ec && fs::exists(status) && !fs::is_regular_file(status)) {
    std::ofstream out(target, std::ios::binary);
    if (!out) throw std::runtime_error("cannot open '" + path + "' for writing");
    writer(out);
    out.flush();
    if (!out) throw std::runtime_error("cannot write '" + path + "'");
    return;
  }
  std::random_device rd;
  // Same directory as the target, so that the rename cannot cross file systems.
  fs::path temp = target;
  temp += ".tmp" + std::to_string(rd());
  try {
    {
      std::ofstream out(temp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot create '" + temp.string() + "'");
      writer(out);
      out.close();
      if (!out) throw std::runtime_error("cannot write '" + temp.string() + "'");
    }
    fs::rename(temp, target);
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
}

}  // namespace dm
