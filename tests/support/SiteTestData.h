#pragma once
// Seeded blows for the site database tests: small records (two force and two acceleration channels of
// noise around a pulse) and solutions with results, different for every seed.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

#include "project/Project.h"
#include "site/SiteBlow.h"

namespace dm::test {

//! A record of \p samples samples that depends on \p seed only.
inline Record siteRecord(std::uint32_t seed, int samples = 64) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Record r;
  r.name = "site blow " + std::to_string(seed);
  r.blow = std::to_string(seed);
  r.pile = PileModel::uniform(12.0 + 0.01 * (seed % 100), 0.01, 2.07e11, 7850.0);
  r.time_s = Eigen::VectorXd::LinSpaced(samples, 0.0, (samples - 1) * 1e-4);
  for (int c = 0; c < 2; ++c) {
    Eigen::VectorXd f(samples), a(samples);
    for (int i = 0; i < samples; ++i) {
      const double pulse = std::exp(-std::pow((i - samples / 4.0) / 4.0, 2));
      f(i) = 1e6 * pulse + 1e3 * noise(rng);
      a(i) = 2e3 * pulse + 5.0 * noise(rng);
    }
    r.force_N.push_back(f);
    r.motion.push_back(a);
  }
  r.extraMetadata = {{"site.seed", std::to_string(seed)}};
  return r;
}

//! A solution of \p elements elements with results (seeded).
inline ProjectSolution siteSolution(std::uint32_t seed, int elements = 6, bool preferred = true) {
  std::mt19937 rng(seed * 7919u + 1u);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  ProjectSolution s;
  s.name = "automatic " + std::to_string(seed);
  s.method = "auto";
  s.preferred = preferred;
  s.soil.ultimate_N = Eigen::VectorXd(elements);
  s.soil.quake_m = Eigen::VectorXd(elements);
  s.soil.damping_Nspm = Eigen::VectorXd(elements);
  for (int i = 0; i < elements; ++i) {
    s.soil.ultimate_N(i) = 1e5 * u(rng);
    s.soil.quake_m(i) = 2.5e-3 * u(rng);
    s.soil.damping_Nspm(i) = 4e4 * u(rng);
  }
  s.precompression_N = 2e4 * u(rng);
  s.quality.quality = 0.05 * u(rng);
  s.quality.e1 = 1e3 * u(rng);
  s.quality.maxForce = 1e6 * u(rng);
  s.maxDamping_N = 3e5 * u(rng);
  s.capacityRange_N = {5e5, 7e5};
  s.iterations = static_cast<int>(seed % 50);
  s.runtime_s = 0.1 * u(rng);
  s.hasResults = true;
  return s;
}

//! A blow of \p eventId numbered \p number, with markers, a conditioning option and one solution.
inline SiteBlow siteBlow(std::int64_t eventId, int number, std::uint32_t seed, int samples = 64) {
  SiteBlow b;
  b.eventId = eventId;
  b.number = number;
  b.depth_m = 10.0 + 0.01 * number;
  b.blowsPer025m = 5.0 + (seed % 7);
  b.stroke_m = 1.5;
  b.dataQuality = QualityStatus::Warn;
  b.blow.record = siteRecord(seed, samples);
  b.blow.impactTime_s = 1.2e-3;
  b.blow.precompression_N = 1.5e4;
  b.blow.timeShift_s = 1e-5;
  b.blow.useForceChannel = {true, false};
  b.blow.finalSet_m = 2.5e-3;
  b.blow.notes = "blow " + std::to_string(number);
  b.blow.solutions.push_back(siteSolution(seed));
  return b;
}

//! Removes a site file and its WAL and shared-memory companions (temporary sites of tests and benchmarks).
inline void removeSiteFiles(const std::string& path) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix, ec);
}

}  // namespace dm::test
