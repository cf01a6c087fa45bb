#pragma once
//! \file InputSampler.h
//! Straight-line resampling of a prescribed input at increasing times (A1: "sequence of straight
//! lines"), zero before t = 0 and before the input starts, held at its last value after it ends.

#include <Eigen/Core>

namespace dm {

class InputSampler {
 public:
  //! Keeps references: \p t and \p y must outlive the sampler. Calls to at() must not go back in time.
  InputSampler(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& y)
      : m_t(t), m_y(y) {}
  double at(double tt) {
    const Eigen::Index n = m_t.size();
    if (tt < m_t(0) || tt < 0.0) return 0.0;  // nothing before impact / before the input starts
    if (tt >= m_t(n - 1)) return m_y(n - 1);
    while (m_k + 1 < n && m_t(m_k + 1) <= tt) ++m_k;
    const double t0 = m_t(m_k);
    const double t1 = m_t(m_k + 1);
    const double w = (t1 > t0) ? (tt - t0) / (t1 - t0) : 0.0;
    return m_y(m_k) + w * (m_y(m_k + 1) - m_y(m_k));
  }

 private:
  const Eigen::Ref<const Eigen::VectorXd>& m_t;
  const Eigen::Ref<const Eigen::VectorXd>& m_y;
  Eigen::Index m_k = 0;
};

}  // namespace dm
