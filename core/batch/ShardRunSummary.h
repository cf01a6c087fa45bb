#pragma once
//! \file ShardRunSummary.h
//! What ShardRunner::run did with its shard's rows.

#include <vector>

namespace dm {

struct ShardRunSummary {
  int rows = 0;                 //!< rows of the shard
  int matched = 0;              //!< matched in this run
  int skipped = 0;              //!< finished before (resume)
  std::vector<int> failedRows;  //!< rows whose file records an error (a missing or bad record, a failed match)
};

}  // namespace dm
