#pragma once
//! \file CushionSpring.h
//! The generator's hammer and pile cushions: compression only, Smith's restitution.

#include <algorithm>

#include "synth/HammerParams.h"

namespace dm {

//! Compression-only cushion with Smith's restitution: loading k c, unloading from c_max with k/e^2.
class CushionSpring {
 public:
  explicit CushionSpring(const CushionParams& p) : m_k(p.stiffness_Npm), m_e2(p.restitution * p.restitution) {}
  [[nodiscard]] double force(double c) const {
    if (c >= m_cMax) return m_k * std::max(c, 0.0);
    return std::max(0.0, m_k * m_cMax - (m_k / m_e2) * (m_cMax - c));
  }
  void commit(double c) { m_cMax = std::max(m_cMax, c); }
  [[nodiscard]] double maxStiffness() const { return m_k / m_e2; }

 private:
  double m_k;
  double m_e2;
  double m_cMax = 0.0;
};

}  // namespace dm
