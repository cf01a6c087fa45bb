#pragma once
//! \file TravellingWaves.h
//! The force waves at the gauges (Rausche 1970, Ch. II; PDA practice): the wave travelling down,
//! WD = (F + Z v)/2, and the wave coming back up with the soil's and the toe's reflections, WU = (F - Z v)/2.
//! The one place of the split for the traces, the match view, the `waves` figure and the PDA quantities.

#include <Eigen/Core>

namespace dm {

//! WD = (F + Z v)/2, N, from the force \p force_N and Z v \p zv_N (same length).
Eigen::VectorXd waveDown(const Eigen::VectorXd& force_N, const Eigen::VectorXd& zv_N);
//! WU = (F - Z v)/2, N, from the force \p force_N and Z v \p zv_N (same length).
Eigen::VectorXd waveUp(const Eigen::VectorXd& force_N, const Eigen::VectorXd& zv_N);

}  // namespace dm
