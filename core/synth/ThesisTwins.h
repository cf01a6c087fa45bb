#pragma once
//! \file ThesisTwins.h
//! Synthetic twins of the thesis's full-scale data sets (Ch. III): generator models built from the
//! Table 3.1 geometry, the Table 3.3 totals and the Table 4.1 damping distribution, so that the
//! Table 3.3 / 3.4 comparison can be repeated against a known truth (data/twins/README.md).

#include <array>
#include <string>
#include <vector>

#include "synth/SynthModel.h"
#include "synth/SynthResult.h"

namespace dm {

//! What the thesis tables say about one data set, in SI.
struct TwinSpec {
  std::string dataSet;                    //!< "3", "5", ... (Table 3.3 first column)
  std::string pileName;                   //!< Table 3.1
  std::string hammer;                     //!< HammerParams::preset id ("delmag-d12" or "link-belt-440")
  double length_m = 0.0;                  //!< Table 3.1 length, taken as the length below the gauges
  double area_m2 = 0.0;                   //!< Table 3.1 steel area
  double shear_N = 0.0;                   //!< S_o, Table 3.3
  double precompression_N = 0.0;          //!< S_p, Table 3.3
  double maxDamping_N = 0.0;              //!< max D, Table 3.3 (the target of the damping scale)
  double skinQuake_m = 0.0;               //!< q_5 of Table 2.1 (the generator has one skin quake)
  double toeQuake_m = 0.0;                //!< q_10 of Table 2.1
  std::array<double, 10> shearWeights{};  //!< relative S_{i,0} of elements 1..10 (10 = toe), sum 1
  std::array<double, 10> dampingZ{};      //!< d_i/(EA/c), Table 4.1
  std::string shearBasis;                 //!< where the shear split comes from (Ch. III text or a choice)
  //! R_o = S_o + S_p: S_p is carried by the elements in proportion to their S_o (App. A3.7).
  [[nodiscard]] double capacity_N() const { return shear_N + precompression_N; }
};

//! The calibrated generator input of one twin and what it produced.
struct TwinBuild {
  TwinSpec spec;
  SynthModel model;
  SynthResult result;
  double dampingScale = 1.0;  //!< factor on the Table 4.1 dampings that gives the Table 3.3 max D
};

//! Builds the twins. Steel, E = 30e6 psi, c = 17,000 ft/s (Ch. III); Table B.1 hammers.
class ThesisTwins {
 public:
  //! Reads table_2_1.csv, table_3_1.csv, table_3_3.csv and table_4_1.csv from \p thesisDir and the shear split
  //! \p shearCsv (columns data_set, pile_name, e1..e10, basis) for data sets 3 and 5-24 (set 12:
  //! the automated solution, not 12m). Throws dm::RecordError (file, line) for bad or missing rows.
  static std::vector<TwinSpec> readSpecs(const std::string& thesisDir, const std::string& shearCsv);
  //! The generator model for \p spec with impact velocity \p impactVelocity_mps and the Table 4.1
  //! dampings multiplied by \p dampingScale. Seed 3000 + data set number; US record units.
  static SynthModel model(const TwinSpec& spec, double impactVelocity_mps, double dampingScale);
  //! Calibrates and generates: the damping scale is iterated until the twin's max D is within 2 % of
  //! Table 3.3's, and the impact velocity starts at 9.6 ft/s (App. B.1) and is raised in steps of
  //! 10 % (at most 20 ft/s) until the permanent set is at least 0.1 in, so that the blow mobilizes the
  //! static resistance, as the thesis's analysed blows did. Deterministic.
  static TwinBuild build(const TwinSpec& spec);
};

}  // namespace dm
