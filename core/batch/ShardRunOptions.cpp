#include "batch/ShardRunOptions.h"

#include <stdexcept>

namespace dm {

void ShardRunOptions::validate() const {
  shard.validate();
  if (outDir.empty()) throw std::invalid_argument("the output folder must be given");
  if (jobs < 1 || jobs > 64) throw std::invalid_argument("jobs must be in [1, 64]");
  if (base.start) throw std::invalid_argument("a manifest batch has no warm start: every blow starts afresh");
  base.validate();
}

}  // namespace dm
