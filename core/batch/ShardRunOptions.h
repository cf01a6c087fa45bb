#pragma once
//! \file ShardRunOptions.h
//! How one process runs its shard of a manifest batch (ShardRunner).

#include <string>

#include "batch/ShardSpec.h"
#include "match/BlowMatcher.h"

namespace dm {

struct ShardRunOptions {
  ShardSpec shard;      //!< which rows
  std::string outDir;   //!< the per-row result files go here (created if missing)
  bool resume = false;  //!< skip rows whose result file holds a finished result of the same row and options
  int jobs = 1;         //!< rows matched at once, one core each
  //! Every row's request before the row's own method and elements; its start must be empty (no warm start in
  //! manifest mode: a blow's result must not depend on which rows share its shard).
  MatchRequest base;
  void validate() const;  //!< throws std::invalid_argument
};

}  // namespace dm
