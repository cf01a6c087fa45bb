#pragma once
//! \file CsvImportSpecJson.h
//! A generic-CSV import mapping saved as JSON, so that it can be reused (`deltamatch-cli import`, the
//! GUI import wizard). Schema in README.md ("Import mappings").

#include <string>

#include <nlohmann/json.hpp>

#include "record/CsvImport.h"

namespace dm {

//! Parses a mapping. Unknown keys, wrong types and invalid mappings throw dm::RecordError naming
//! \p sourceName and the key (line 0).
CsvImportSpec importSpecFromJson(const nlohmann::json& j, const std::string& sourceName);
//! Reads and parses a mapping file; errors name the file.
CsvImportSpec readImportSpec(const std::string& path);
//! The mapping as JSON (SI pile quantities; a uniform pile: the first segment is written);
//! importSpecFromJson(importSpecToJson(s)) gives s for a uniform pile.
nlohmann::json importSpecToJson(const CsvImportSpec& spec);

}  // namespace dm
