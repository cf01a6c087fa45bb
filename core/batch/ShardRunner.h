#pragma once
//! \file ShardRunner.h
//! Runs one shard of a manifest batch: every blow of the shard matched on its own, from the thesis routine
//! (no warm start from a neighbour, so that the result does not depend on the sharding) and without the
//! optimizer's wall-clock limit (the iteration limits end the fit; a time limit would make the result depend on
//! the load), each written atomically to its RowResultFile in the output folder.

#include <functional>
#include <string>

#include "batch/BatchManifest.h"
#include "batch/ShardRunOptions.h"
#include "batch/ShardRunSummary.h"

namespace dm {

class ShardRunner {
 public:
  //! Called after each row, from the thread that ran it, one call at a time: the row and "matched",
  //! "skipped" or "failed: REASON".
  using RowCallback = std::function<void(const ManifestRow& row, const std::string& status)>;

  //! Checks \p options and every row's request (throws std::invalid_argument naming the manifest row)
  //! before any work.
  ShardRunner(const BatchManifest& manifest, ShardRunOptions options);

  //! Rows of the shard, in manifest order.
  [[nodiscard]] const std::vector<const ManifestRow*>& rows() const { return m_rows; }

  //! Matches the shard's rows (\p onRow: progress). A row whose record cannot be read or matched gets a file
  //! with its error and the others go on; the summary lists it. A `site:` row reads its blow from the site file
  //! (read-only; its stored markers, conditioning and embedment apply) and its file also gets `site`, what
  //! `merge --site` stores; a site, pile, event or blow that is not there is the row's error, naming the
  //! manifest's file and line. Throws std::runtime_error only when a result
  //! file cannot be written.
  ShardRunSummary run(const RowCallback& onRow = {}) const;

 private:
  const BatchManifest& m_manifest;
  ShardRunOptions m_options;
  std::vector<const ManifestRow*> m_rows;
};

}  // namespace dm
