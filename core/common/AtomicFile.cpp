#include "common/AtomicFile.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

namespace dm {

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  namespace fs = std::filesystem;
  const fs::path target(path);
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
    std::error_code ec;
    fs::remove(temp, ec);
    throw;
  }
}

}  // namespace dm
