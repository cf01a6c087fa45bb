#pragma once
//! \file CsvImportSpecJson.h
//! A generic-CSV import mapping saved as JSON, so that it can be reused (`deltamatch-cli import`, the
//! GUI import wizard). Schema in README.md ("Import mappings").

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "record/CsvImport.h"

namespace dm {

//! Parses a mapping. The pile is one uniform set of keys, or {"segments": [{the same keys}, ...]} top
//! first for a spliced or non-uniform pile. Unknown keys, wrong types and invalid mappings throw dm::RecordError naming
//! \p sourceName and the key (line 0).
CsvImportSpec importSpecFromJson(const nlohmann::json& j, const std::string& sourceName);
//! Reads and parses a mapping file; errors name the file.
CsvImportSpec readImportSpec(const std::string& path);
//! As readImportSpec(path), but a mapping without "columns" is completed from \p dataFile by dm::autodetectCsv:
//! its columns, and its delimiter, decimal, skip_lines and header where the mapping does not give them (so a
//! mapping may hold only the pile). \p notes (if given) receives the detection's notes. Errors name the file.
CsvImportSpec readImportSpec(const std::string& path, const std::string& dataFile, std::vector<std::string>* notes);
//! The mapping as JSON (SI pile quantities; a pile of several segments as "pile": {"segments": [...]},
//! top first); importSpecFromJson(importSpecToJson(s)) gives s.
nlohmann::json importSpecToJson(const CsvImportSpec& spec);

}  // namespace dm
