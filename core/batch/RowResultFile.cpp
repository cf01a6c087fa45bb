#include "batch/RowResultFile.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <system_error>

namespace dm {

namespace {
constexpr std::string_view kPrefix = "row-";
constexpr std::string_view kSuffix = ".json";
}  // namespace

std::string RowResultFile::fileName(int row) {
  std::array<char, 32> digits{};
  std::snprintf(digits.data(), digits.size(), "%06d", row);
  return std::string(kPrefix) + digits.data() + std::string(kSuffix);
}

std::optional<int> RowResultFile::rowOf(std::string_view fileName) {
  if (!fileName.starts_with(kPrefix) || !fileName.ends_with(kSuffix)) return std::nullopt;
  const std::string_view digits = fileName.substr(kPrefix.size(), fileName.size() - kPrefix.size() - kSuffix.size());
  if (digits.size() < 6 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  int row = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), row);
  if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return row;
}

nlohmann::json RowResultFile::optionsJson(const MatchRequest& request) {
  return {{"method", toString(request.method)},
          {"elements", request.elements},
          {"pile_model", toString(request.pileModel)},
          {"lumped_pile_masses", request.lumpedPileMasses},
          {"embedment_m", request.embedment_m ? nlohmann::json(*request.embedment_m) : nlohmann::json(nullptr)}};
}

nlohmann::json RowResultFile::make(const ManifestRow& row, const MatchRequest& request) {
  return {{"row", row.index},
          {"line", row.line},
          {"manifest_row", row.toJson()},
          {"record", row.recordPath},
          {"options", optionsJson(request)}};
}

std::optional<nlohmann::json> RowResultFile::read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return std::nullopt;  // a parse error gives a discarded value, not an object
  return j;
}

bool RowResultFile::isFinished(const nlohmann::json& j, const ManifestRow& row, const MatchRequest& request) {
  const auto it = j.find("row");
  return it != j.end() && *it == row.index && j.contains("result") &&
         j.value("manifest_row", nlohmann::json()) == row.toJson() &&
         j.value("options", nlohmann::json()) == optionsJson(request);
}

}  // namespace dm
