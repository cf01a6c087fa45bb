#include "site/SetupAnalysis.h"

namespace dm {

SetupAnalysis::SetupAnalysis(const std::vector<SiteEventResult>& events) {
  for (const SiteEventResult& e : events) {
    if (!e.blow) continue;
    SetupPoint p;
    p.kind = e.event.kind;
    p.dateTime = e.event.dateTime;
    p.days = SiteEvent::days(e.event.dateTime);
    p.blowNumber = e.blow->number;
    p.result = e.blow->result;
    m_points.push_back(p);
  }
  for (std::size_t i = 0; i < m_points.size(); ++i) {
    if (m_points[i].kind == SiteEventKind::EndOfDrive && !m_reference) m_reference = i;
    if (m_points[i].kind != SiteEventKind::EndOfDrive) m_restrike = i;  // by date: the last one stays
  }
  const double origin = m_points.empty() ? 0.0 : m_points[m_reference.value_or(0)].days;
  for (SetupPoint& p : m_points) p.days -= origin;
}

std::optional<double> SetupAnalysis::setupFactor() const {
  if (!m_reference || !m_restrike) return std::nullopt;
  return m_points[*m_restrike].result.capacity_N / m_points[*m_reference].result.capacity_N;
}

std::optional<double> SetupAnalysis::shaftSetupFactor() const {
  if (!m_reference || !m_restrike || !(m_points[*m_reference].result.shaft_N > 0.0)) return std::nullopt;
  return m_points[*m_restrike].result.shaft_N / m_points[*m_reference].result.shaft_N;
}

}  // namespace dm
