#include "synth/SynthSoil.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dm {

namespace {
void checkLayers(const std::vector<ShaftLayer>& layers, double& sum);
void checkNonNegative(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0)
    throw std::invalid_argument(std::string("soil ") + name + " must be finite and >= 0, got " + std::to_string(value));
}
}  // namespace

void SynthSoil::validate() const {
  checkNonNegative(shaftUltimate_N, "shaft ultimate");
  checkNonNegative(skinQuake_m, "skin quake");
  checkNonNegative(skinDamping_Nspm, "skin damping");
  checkNonNegative(toeUltimate_N, "toe ultimate");
  checkNonNegative(toeQuake_m, "toe quake");
  checkNonNegative(toeDamping_Nspm, "toe damping");
  if (shaftUltimate_N > 0.0 && skinQuake_m <= 0.0) throw std::invalid_argument("soil skin quake must be > 0");
  if (toeUltimate_N > 0.0 && toeQuake_m <= 0.0) throw std::invalid_argument("soil toe quake must be > 0");
  if (shape == ShaftShape::List) {
    if (layers.empty()) throw std::invalid_argument("soil shaft shape 'list' needs at least one layer");
    double sum = 0.0;
    checkLayers(layers, sum);
    if (sum <= 0.0 && (shaftUltimate_N > 0.0 || skinDamping_Nspm > 0.0))
      throw std::invalid_argument("soil layers carry no weight but the shaft has resistance or damping");
  }
  if (!dampingLayers.empty()) {
    double sum = 0.0;
    checkLayers(dampingLayers, sum);
    if (sum <= 0.0 && skinDamping_Nspm > 0.0)
      throw std::invalid_argument("soil damping layers carry no weight but the skin has damping");
  }
}

namespace {
void checkLayers(const std::vector<ShaftLayer>& layers, double& sum) {
  for (const auto& l : layers) {
    if (!std::isfinite(l.from_m) || !std::isfinite(l.to_m) || l.from_m < 0.0 || l.to_m <= l.from_m)
      throw std::invalid_argument("soil layer needs 0 <= from < to, got [" + std::to_string(l.from_m) + ", " +
                                  std::to_string(l.to_m) + "]");
    checkNonNegative(l.weight, "layer weight");
    sum += l.weight * (l.to_m - l.from_m);
  }
}

//! Normalized overlap weights of \p layers on \p elements equal elements; all zero if nothing overlaps.
std::vector<double> layerWeights(const std::vector<ShaftLayer>& layers, int elements, double length_m) {
  const double dx = length_m / elements;
  std::vector<double> w(static_cast<std::size_t>(elements), 0.0);
  double sum = 0.0;
  for (int k = 0; k < elements; ++k) {
    const double top = k * dx;
    const double bottom = (k + 1) * dx;
    for (const auto& l : layers) {
      const double overlap = std::min(bottom, l.to_m) - std::max(top, l.from_m);
      if (overlap > 0.0) w[static_cast<std::size_t>(k)] += l.weight * overlap;
    }
    sum += w[static_cast<std::size_t>(k)];
  }
  if (sum > 0.0)
    for (double& v : w) v /= sum;
  return w;
}
}  // namespace

std::vector<double> SynthSoilElements::dampingWeights(const SynthSoil& soil, int elements, double length_m) {
  if (soil.dampingLayers.empty()) return shapeWeights(soil, elements, length_m);
  if (elements < 1 || !(length_m > 0.0)) throw std::invalid_argument("soil distribution needs elements and a length");
  std::vector<double> w = layerWeights(soil.dampingLayers, elements, length_m);
  double sum = 0.0;
  for (double v : w) sum += v;
  if (sum <= 0.0 && soil.skinDamping_Nspm > 0.0)
    throw std::invalid_argument("soil damping layers do not overlap the pile below the gauges");
  return w;
}

std::vector<double> SynthSoilElements::shapeWeights(const SynthSoil& soil, int elements, double length_m) {
  if (elements < 1 || !(length_m > 0.0)) throw std::invalid_argument("soil distribution needs elements and a length");
  if (soil.shape == ShaftShape::List) {
    std::vector<double> w = layerWeights(soil.layers, elements, length_m);
    double sum = 0.0;
    for (double v : w) sum += v;
    if (sum <= 0.0 && (soil.shaftUltimate_N > 0.0 || soil.skinDamping_Nspm > 0.0))
      throw std::invalid_argument("soil layers do not overlap the pile below the gauges");
    return w;
  }
  const double dx = length_m / elements;
  std::vector<double> w(static_cast<std::size_t>(elements), 0.0);
  for (int k = 0; k < elements; ++k) {
    const double top = k * dx;
    const double bottom = (k + 1) * dx;
    double value = 0.0;
    switch (soil.shape) {
      case ShaftShape::Uniform:
        value = dx;
        break;
      case ShaftShape::Triangular:
        value = 0.5 * (top + bottom) * dx;
        break;  // integral of x over the element
      case ShaftShape::List:
        break;  // handled above
    }
    w[static_cast<std::size_t>(k)] = value;
  }
  double sum = 0.0;
  for (double v : w) sum += v;
  if (sum <= 0.0) {
    if (soil.shaftUltimate_N > 0.0 || soil.skinDamping_Nspm > 0.0)
      throw std::invalid_argument("soil layers do not overlap the pile below the gauges");
    return w;
  }
  for (double& v : w) v /= sum;
  return w;
}

SynthSoilElements SynthSoilElements::distribute(const SynthSoil& soil, int elements, double length_m) {
  soil.validate();
  const std::vector<double> w = shapeWeights(soil, elements, length_m);
  const std::vector<double> wd = dampingWeights(soil, elements, length_m);
  SynthSoilElements e;
  const double dx = length_m / elements;
  for (int k = 0; k < elements; ++k) {
    const double wk = w[static_cast<std::size_t>(k)];
    e.bottom_m.push_back(k + 1 == elements ? length_m : (k + 1) * dx);
    e.skinUltimate_N.push_back(soil.shaftUltimate_N * wk);
    // Without damping layers, damping follows the ultimate (d_i proportional to S_{i,0}), Smith-type.
    e.skinDamping_Nspm.push_back(soil.skinDamping_Nspm * wd[static_cast<std::size_t>(k)]);
  }
  return e;
}

ShaftShape parseShaftShape(const std::string& text) {
  if (text == "uniform") return ShaftShape::Uniform;
  if (text == "triangular") return ShaftShape::Triangular;
  if (text == "list") return ShaftShape::List;
  throw std::invalid_argument("unknown shaft shape '" + text + "' (expected uniform, triangular or list)");
}

std::string toString(ShaftShape shape) {
  switch (shape) {
    case ShaftShape::Uniform:
      return "uniform";
    case ShaftShape::Triangular:
      return "triangular";
    case ShaftShape::List:
      return "list";
  }
  return "uniform";
}

}  // namespace dm
