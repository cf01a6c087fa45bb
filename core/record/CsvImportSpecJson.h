#pragma once
//! \file CsvImportSpecJson.h
//! A generic-CSV import mapping saved as JSON, so that it can be reused (`deltamatch-cli import`, the
//! GUI import wizard). Schema in README.md ("Import mappings").

#include <string>

#include <nlohmann/json.hpp>

#include "record/CsvImport.h"

namespace dm {

//! Parses a mapping. The pile is one uniform set of keys, or {"segments": [{the same keys}, ...]} top
//! first for a spliced or non-uniform pile. Unknown keys, wrong types and invalid mappings throw dm::RecordError naming
//! \p sourceName and the key (line 0).
CsvImportSpec importSpecFromJson(const nlohmann::json& j, const std::string& sourceName);
//! Reads and parses a mapping file; errors name the file.
CsvImportSpec readImportSpec(const std::string& path);
//! The mapping as JSON (SI pile quantities; a pile of several segments as "pile": {"segments": [...]},
//! top first); importSpecFromJson(importSpecToJson(s)) gives s.
nlohmann::json importSpecToJson(const CsvImportSpec& spec);

}  // namespace dm
