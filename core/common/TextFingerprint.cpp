#include "common/TextFingerprint.h"

#include <array>
#include <cstdint>
#include <cstdio>

namespace dm {

std::string textFingerprint(std::string_view text) {
  constexpr std::uint64_t kOffsetBasis = 14695981039346656037ULL;
  constexpr std::uint64_t kPrime = 1099511628211ULL;
  std::uint64_t h = kOffsetBasis;
  for (const char c : text) {
    h ^= static_cast<std::uint64_t>(static_cast<unsigned char>(c));
    h *= kPrime;
  }
  std::array<char, 32> hex{};
  std::snprintf(hex.data(), hex.size(), "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + hex.data();
}

}  // namespace dm
