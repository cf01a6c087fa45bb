#include "batch/ManifestRow.h"

namespace dm {

nlohmann::json ManifestRow::toJson() const {
  nlohmann::json j;
  j["record"] = record;
  if (method) j["method"] = toString(*method);
  if (elements) j["elements"] = *elements;
  return j;
}

MatchRequest ManifestRow::request(const MatchRequest& base) const {
  MatchRequest r = base;
  if (method) r.method = *method;
  if (elements) r.elements = *elements;
  return r;
}

}  // namespace dm
