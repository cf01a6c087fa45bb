#pragma once
//! \file MatchReportJson.h
//! The documented JSON form of a match result (the `deltamatch-cli match` contract, README). SI units.

#include <nlohmann/json.hpp>

#include "match/BlowMatcher.h"
#include "record/BlowSignals.h"
#include "statics/ResultsTableParams.h"

namespace dm {

//! Keys: precompression_N, impact_time_s, t_max_velocity_s, two_L_over_c_s, impedance_Nspm,
//! shear_total_N, toe_N, shaft_N (dynamic), capacity_N (= shear_total_N + precompression_N, a negative S_p pick
//! counting as 0), toe_capacity_N and shaft_capacity_N (static: with the share of S_p each carries), capacity_range_N,
//! toe_range_N, shaft_range_N, max_damping_N, match_quality, E1_N, E2_N, E3_N, CR1_N, CR2_N, CR3_N,
//! elements_detail [{index, depth_m, S0_N, quake_m, damping_Nspm}], phase {I_N, II_N, IIA_N,
//! III_shear_N, III_max_damping_N, case_rsp_N} (null where a method does not apply), static_curve
//! [[load_N, top_displacement_m], ...], max_top_displacement_m, method, status (in words), termination (MatchStatus
//! identifier), iterations, runtime_s; with model effects also effects [{name, parameters {NAME: value}}].
//! Issue #18: static_toe_curve [[load_N, toe_displacement_m], ...] (the same points as static_curve),
//! uplift_curve and uplift_toe_curve (StaticAnalysis::uplift: [[pull_N, upward displacement_m], ...]),
//! tension_ratio, final_top_displacement_m; extrema [{depth_m, max_compression_N, max_tension_N,
//! max_compression_Pa, max_tension_Pa, max_velocity_mps, max_displacement_m, max_energy_J}] (PileExtrema, top
//! to toe) and extrema_peaks {compression_N, tension_N, compression_Pa, tension_Pa, velocity_mps,
//! displacement_m, energy_J: {value, depth_m, time_s}}; results_table {elements [{index, toe, depth_top_m,
//! depth_m, Ru_N, pile_force_N, sum_Ru_N, unit_resistance_Npm, unit_resistance_Pa, smith_damping_spm,
//! quake_m, damping_Nspm}], totals {Ru_N, Rs_N, Rb_N, smith_damping_shaft_spm, smith_damping_toe_spm,
//! case_damping_shaft, case_damping_toe, case_damping_total, quake_shaft_m, quake_toe_m, max_displacement_m,
//! final_displacement_m}, perimeter_m, toe_area_m2} (ResultsTable with \p table; null where a value does not
//! apply).
nlohmann::json matchReportToJson(const MatchReport& report, const BlowSignals& blow,
                                 const ResultsTableParams& table = {});

}  // namespace dm
