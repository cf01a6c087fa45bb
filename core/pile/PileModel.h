#pragma once
//! \file PileModel.h
//! The pile below the gauges as a list of uniform segments, top first.

#include <vector>

#include "pile/LumpedPile.h"
#include "pile/PileCrackZone.h"
#include "pile/PilePlug.h"
#include "pile/PileSegment.h"
#include "pile/PileSplice.h"

namespace dm {

//! Pile geometry and material below the gauges. Uniform piles have one segment; tapered,
//! spliced or damaged piles are a list of segments (top first).
class PileModel {
 public:
  PileModel() = default;
  //! Throws std::invalid_argument if the list is empty or any segment is invalid.
  explicit PileModel(std::vector<PileSegment> segments);
  static PileModel uniform(double length_m, double area_m2, double modulus_Pa, double density_kgpm3);

  [[nodiscard]] const std::vector<PileSegment>& segments() const { return m_segments; }
  [[nodiscard]] bool empty() const { return m_segments.empty(); }
  [[nodiscard]] double length() const;          //!< L, m
  [[nodiscard]] double waveSpeedAtTop() const;  //!< c of the top segment
  [[nodiscard]] double impedanceAtTop() const;  //!< EA/c of the top segment (the record's Z)
  [[nodiscard]] double travelTime() const;      //!< L/c = sum of segment L_k/c_k, s
  [[nodiscard]] double mass() const;            //!< total mass, kg
  //! Segment at depth x (clamped to the pile).
  [[nodiscard]] const PileSegment& segmentAt(double depth_m) const;
  //! The same pile below the gauges: the same segments, each with the same length, area, modulus and density
  //! to 1e-9 relative. The one rule for warm-starting a blow from the previous blow's soil (batch, the GUI's
  //! Match all): a start from another pile would mislead the optimizer.
  [[nodiscard]] bool samePileAs(const PileModel& other) const;

  //! Split into n elements (A1.1, A1.2) with the gauges at the middle of the top element and the toe mass at
  //! the toe (half elements at both ends), so that dL = L / (n - 1) and the springs span L. Masses integrate rho*A over
  //! each element; springs join element centres in series. Throws std::invalid_argument if n < 2 or n > 2000.
  [[nodiscard]] LumpedPile discretize(int n) const;

  //! The soil plug at the toe (none by default); both pile models carry it (PilePlug).
  [[nodiscard]] const PilePlug& plug() const { return m_plug; }
  //! Throws std::invalid_argument for a negative or non-finite mass or damping.
  void setPlug(const PilePlug& plug);
  //! Splices with slack (none by default), in any order; both pile models carry them (PileSplice).
  [[nodiscard]] const std::vector<PileSplice>& splices() const { return m_splices; }
  //! Throws std::invalid_argument for a splice outside the pile or a negative slack or limit.
  void setSplices(std::vector<PileSplice> splices);
  //! Zones cracked in tension (none by default), sorted by depth; only the lumped model carries them
  //! (PileCrackZone; CharacteristicsMesh::build refuses them, ForwardModel switches to the lumped model).
  [[nodiscard]] const std::vector<PileCrackZone>& crackZones() const { return m_crackZones; }
  //! Throws std::invalid_argument for a zone outside the pile, a ratio outside (0, 1] or overlapping zones.
  void setCrackZones(std::vector<PileCrackZone> zones);
  //! The same plug, splices and crack zones as \p other (after the segments were rebuilt, e.g. impedance_change).
  void copyAttachments(const PileModel& other);

 private:
  std::vector<PileSegment> m_segments;
  PilePlug m_plug;
  std::vector<PileSplice> m_splices;
  std::vector<PileCrackZone> m_crackZones;
};

}  // namespace dm
