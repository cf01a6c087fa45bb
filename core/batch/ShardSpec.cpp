#include "batch/ShardSpec.h"

#include <charconv>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace dm {

namespace {

// A whole non-negative decimal integer, nothing before or after it.
bool parseCount(std::string_view text, int& value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && value >= 0;
}

}  // namespace

void ShardSpec::validate() const {
  if (count < 1) throw std::invalid_argument("the shard count must be at least 1");
  if (index < 0 || index >= count)
    throw std::invalid_argument("shard " + std::to_string(index) + "/" + std::to_string(count) +
                                ": the shard index must be in [0, " + std::to_string(count - 1) + "] (0-based)");
}

ShardSpec ShardSpec::parse(const std::string& text) {
  const std::string_view t(text);
  const std::size_t slash = t.find('/');
  ShardSpec s;
  if (slash == std::string_view::npos || !parseCount(t.substr(0, slash), s.index) ||
      !parseCount(t.substr(slash + 1), s.count))
    throw std::invalid_argument("shard '" + text + "' is not I/N (e.g. 0/4)");
  s.validate();
  return s;
}

}  // namespace dm
