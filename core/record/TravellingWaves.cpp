#include "record/TravellingWaves.h"

#include <stdexcept>

namespace dm {

namespace {

void checkSizes(const Eigen::VectorXd& force_N, const Eigen::VectorXd& zv_N) {
  if (force_N.size() != zv_N.size()) throw std::invalid_argument("waves: force and Z v differ in length");
}

}  // namespace

Eigen::VectorXd waveDown(const Eigen::VectorXd& force_N, const Eigen::VectorXd& zv_N) {
  checkSizes(force_N, zv_N);
  return 0.5 * (force_N + zv_N);
}

Eigen::VectorXd waveUp(const Eigen::VectorXd& force_N, const Eigen::VectorXd& zv_N) {
  checkSizes(force_N, zv_N);
  return 0.5 * (force_N - zv_N);
}

}  // namespace dm
