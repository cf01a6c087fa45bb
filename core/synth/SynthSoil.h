#pragma once
//! \file SynthSoil.h
//! Soil of the synthetic blow given as a distribution, and its expansion to per-element values.

#include <string>
#include <vector>

namespace dm {

//! How the shaft resistance is spread along the embedded length below the gauges.
enum class ShaftShape {
  Uniform,     //!< constant unit friction
  Triangular,  //!< unit friction growing linearly from 0 at the gauges to the toe
  List         //!< piecewise-constant relative unit friction from a list of depth layers
};

//! One depth band of relative unit shaft friction (ShaftShape::List).
struct ShaftLayer {
  double from_m = 0.0;  //!< top of the band below the gauges
  double to_m = 0.0;    //!< bottom of the band
  double weight = 0.0;  //!< relative unit friction (per m), >= 0
};

//! Soil input: totals, shape, quakes and dampings (App. C: R = S + D, (C.1)-(C.6)). SI.
struct SynthSoil {
  double shaftUltimate_N = 0.0;  //!< sum of the skin S_{i,0}
  ShaftShape shape = ShaftShape::Uniform;
  std::vector<ShaftLayer> layers;  //!< used when shape == List
  //! Relative skin damping per depth band. Empty: the skin damping follows the ultimate. Used by the
  //! thesis twins, whose damping is placed by Table 4.1 independently of the shear.
  std::vector<ShaftLayer> dampingLayers;
  double skinQuake_m = 0.0025;    //!< q on every skin element
  double skinDamping_Nspm = 0.0;  //!< total skin damping, spread like the ultimate
  double toeUltimate_N = 0.0;     //!< S_{n,0}
  double toeQuake_m = 0.0025;     //!< q_n
  double toeDamping_Nspm = 0.0;   //!< d_n, acts in compression only (C.6)
  void validate() const;          //!< throws std::invalid_argument
};

//! Per-element soil of the generator's pile: element k (0-based) spans [k dx, (k+1) dx] below the gauges.
struct SynthSoilElements {
  std::vector<double> bottom_m;          //!< lower end of each element (the depth x_i reported in the truth)
  std::vector<double> skinUltimate_N;    //!< per element
  std::vector<double> skinDamping_Nspm;  //!< per element
  //! Relative weight of each element in the shaft distribution, normalized to sum 1.
  static std::vector<double> shapeWeights(const SynthSoil& soil, int elements, double length_m);
  //! Relative weight of each element in the skin damping: dampingLayers if given, else shapeWeights.
  static std::vector<double> dampingWeights(const SynthSoil& soil, int elements, double length_m);
  //! Spread the totals of \p soil over \p elements equal elements of a pile \p length_m long.
  static SynthSoilElements distribute(const SynthSoil& soil, int elements, double length_m);
};

//! "uniform" | "triangular" | "list"; throws std::invalid_argument otherwise.
ShaftShape parseShaftShape(const std::string& text);
std::string toString(ShaftShape shape);

}  // namespace dm
