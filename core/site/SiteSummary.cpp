#include "site/SiteSummary.h"

#include <algorithm>
#include <utility>

#include "site/SiteDatabase.h"

namespace dm {

SiteSummary::SiteSummary(const SiteDatabase& db) {
  for (const SitePileSummary& p : db.listPiles()) {
    SitePileVerdict v;
    v.pileName = p.name;
    v.requiredCapacity_N = p.requiredCapacity_N;
    for (const SiteEventResult& e : db.eventResults(p.id))  // by date: the last with a result governs
      if (e.blow) v.governing = e;
    m_verdicts.push_back(std::move(v));
  }
  sort();
}

SiteSummary::SiteSummary(std::vector<SitePileVerdict> verdicts) : m_verdicts(std::move(verdicts)) { sort(); }

void SiteSummary::sort() {
  std::stable_sort(m_verdicts.begin(), m_verdicts.end(), [](const SitePileVerdict& a, const SitePileVerdict& b) {
    const std::optional<double> ra = a.ratio();
    const std::optional<double> rb = b.ratio();
    if (ra && rb) return *ra < *rb;
    if (ra != rb) return ra.has_value();
    return a.pileName < b.pileName;
  });
}

int SiteSummary::passing() const {
  return static_cast<int>(
      std::count_if(m_verdicts.begin(), m_verdicts.end(), [](const SitePileVerdict& v) { return v.passes() == true; }));
}

int SiteSummary::failing() const {
  return static_cast<int>(std::count_if(m_verdicts.begin(), m_verdicts.end(),
                                        [](const SitePileVerdict& v) { return v.passes() == false; }));
}

}  // namespace dm
