#include "record/TextFileCheck.h"

#include <array>
#include <cstdio>
#include <fstream>

#include "record/RecordError.h"

namespace dm {

void checkTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path, 0, "cannot open file");
  std::array<char, 65536> buffer{};
  in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  const auto n = static_cast<std::size_t>(in.gcount());
  const auto byte = [&buffer](std::size_t i) { return static_cast<unsigned char>(buffer[i]); };
  if (n >= 2 && ((byte(0) == 0xFF && byte(1) == 0xFE) || (byte(0) == 0xFE && byte(1) == 0xFF))) return;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char b = byte(i);
    const bool text = b >= 0x20 || b == '\t' || b == '\n' || b == '\r' || b == '\f';
    if (text && b != 0x7F) continue;
    std::array<char, 8> hex{};
    std::snprintf(hex.data(), hex.size(), "0x%02X", b);
    throw RecordError(path, 0,
                      "not a text file (byte " + std::string(hex.data()) + " at offset " + std::to_string(i) +
                          "): choose a CSV/ASCII text file (binary data, an image or a UTF-16 file without a "
                          "byte order mark cannot be imported)");
  }
}

}  // namespace dm
