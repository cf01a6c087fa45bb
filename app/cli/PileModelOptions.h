#pragma once
// The pile-model options that match and batch share: --lumped-masses and the embedment (--embedment-m or
// --embedment-ft). The rules they set are in core (MatchRequest::lumpedPileMasses, embedment_m).

#include <CLI/CLI.hpp>

#include "match/BlowMatcher.h"

namespace dm::cli {

class PileModelOptions {
 public:
  //! Adds --lumped-masses, --embedment-m and --embedment-ft (mutually exclusive) to \p cmd.
  void addTo(CLI::App* cmd);
  //! Sets them on \p request; throws InputError when an embedment is given with a method other than auto.
  void applyTo(MatchRequest& request) const;

 private:
  int m_lumpedMasses = 0;
  double m_embedmentM = 0.0;
  double m_embedmentFt = 0.0;
};

}  // namespace dm::cli
