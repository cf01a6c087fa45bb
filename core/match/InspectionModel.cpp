#include "match/InspectionModel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "diagnose/EffectExtension.h"

namespace dm {

void InspectionModelParams::validate() const { forward.validate(); }

namespace {
void checkSoil(const SoilParameters& soil, int elements) {
  if (soil.size() != elements)
    throw std::invalid_argument("inspection: the soil has " + std::to_string(soil.size()) +
                                " elements, the forward model " + std::to_string(elements));
  soil.validate();
}

void checkPrecompression(double sp) {
  if (!std::isfinite(sp) || sp < 0.0) throw std::invalid_argument("inspection: S_p must be finite and >= 0");
}

const ForwardModelParams& validated(const InspectionModelParams& p) {
  p.validate();
  return p.forward;
}
}  // namespace

InspectionModel::InspectionModel(const BlowSignals& blow, const SoilParameters& soil, double precompression_N,
                                 InspectionModelParams params)
    : m_forward(blow, validated(params)) {
  checkSoil(soil, m_forward.elements());
  checkPrecompression(precompression_N);
  m_soil = soil;
  m_precompression = precompression_N;
  rerun();
}

void InspectionModel::setSoil(const SoilParameters& soil) {
  checkSoil(soil, m_forward.elements());
  m_soil = soil;
  rerun();
}

void InspectionModel::setEffects(const ModelEffects& effects) {
  for (const ModelEffect& e : effects.effects()) e.validate(pileLength());
  m_effects = effects;
  rerun();
}

void InspectionModel::setPrecompression(double precompression_N) {
  checkPrecompression(precompression_N);
  m_precompression = precompression_N;
}

void InspectionModel::rerun() {
  if (m_effects.empty()) {
    // The fast path of the thesis's model: the solver reuses its history buffers (EditRerunBench).
    m_forward.simulate(m_forward.soilModel(m_soil), m_result);
    m_computed = m_forward.computedForce(m_result);
    m_windows = m_forward.windowsFor(m_result);
    m_quality = evaluateMatch(m_forward.time(), m_forward.measuredForce(), m_computed, m_windows);
  } else {
    // The same analysis the doctor fits with, so a hand-set effect and a diagnosed one compare.
    const double lag = m_effects.signalLag_s();
    m_result = EffectExtension::simulate(m_forward, m_soil, m_effects);
    m_computed = m_forward.computedForce(m_result, lag);
    m_windows = m_forward.windowsFor(m_result);
    m_quality = m_forward.quality(m_result, lag);
  }

  // Each soil element's damping summed over its mesh points (ForwardModel::elementMap, as spread).
  const int n = m_forward.elements();
  m_maxDamping = Eigen::VectorXd::Zero(n);
  if (m_result.dampingSoil.rows() != m_forward.meshPoints() || m_result.dampingSoil.cols() == 0) return;
  const Eigen::MatrixXd d =
      m_forward.subdivisions() == 1 ? m_result.dampingSoil : m_forward.elementMap().gatherRows(m_result.dampingSoil);
  for (int e = 0; e < n; ++e) m_maxDamping(e) = d.row(e).cwiseAbs().maxCoeff();
}

}  // namespace dm
