#include "PileModelOptions.h"

#include "CliCommands.h"
#include "units/Units.h"

namespace dm::cli {

void PileModelOptions::addTo(CLI::App* cmd) {
  cmd->add_option("--lumped-masses", m_lumpedMasses,
                  "lumped pile masses at least, for --pile-model lumped with method auto (default 40; 160 removes "
                  "most of the numerical dispersion at about 16x the run time)")
      ->check(CLI::Range(2, 2000));
  auto* metres = cmd->add_option("--embedment-m", m_embedmentM,
                                 "length of the pile in the soil, m (method auto): the soil elements act over the "
                                 "embedded part only, the top element carries soil where it reaches (default: not "
                                 "given, no soil on the top element)")
                     ->check(CLI::PositiveNumber);
  cmd->add_option("--embedment-ft", m_embedmentFt, "the same in ft")->check(CLI::PositiveNumber)->excludes(metres);
}

void PileModelOptions::applyTo(MatchRequest& request) const {
  request.lumpedPileMasses = m_lumpedMasses;
  if (m_embedmentM > 0.0) request.embedment_m = m_embedmentM;
  if (m_embedmentFt > 0.0) request.embedment_m = m_embedmentFt * units::ft;
  if (request.embedment_m && request.method != MatchMethod::Auto)
    throw InputError("--embedment-m/-ft needs --method auto");
}

}  // namespace dm::cli
