#pragma once
//! \file ShardSpec.h
//! Which rows of a batch manifest one process takes (`deltamatch-cli batch --shard I/N`).

#include <string>

namespace dm {

//! Shard \p index of \p count (0-based): the rows whose index % count == index. Round robin rather than
//! contiguous runs, so that a manifest in blow order spreads its (similar) neighbours over the shards.
struct ShardSpec {
  int index = 0;
  int count = 1;
  void validate() const;  //!< throws std::invalid_argument unless count >= 1 and 0 <= index < count
  //! True if manifest row \p row (0-based) belongs to this shard.
  [[nodiscard]] bool contains(int row) const { return row % count == index; }
  //! Parses "I/N" (e.g. "3/4") and validates it; throws std::invalid_argument naming the text.
  static ShardSpec parse(const std::string& text);
};

}  // namespace dm
