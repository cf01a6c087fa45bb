#pragma once
//! \file ProjectFile.h
//! The project file: JSON, `"format": "deltamatch-project"`, `"version": 3` (schema in README.md);
//! versions 1 and 2 are migrated on reading (their solutions get `"results": null` and the first one
//! is marked preferred).
//! Data only: nothing in it is executed. Paths are stored relative to the project's folder where
//! possible and resolved against it on reading.

#include <cstddef>
#include <istream>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "project/Project.h"

namespace dm {

class ProjectFile {
 public:
  static constexpr std::size_t kMaxBytes = 256u << 20;  //!< larger files are refused
  static constexpr int kMaxDepth = 32;                  //!< deeper JSON nesting is refused
  static constexpr std::size_t kMaxBlows = 10000;

  //! Reads \p path. Throws dm::RecordError naming the file, the line (for JSON syntax errors) and the
  //! problem: not a project, a newer version, missing or mistyped keys, a record that can be read
  //! neither from its path nor from the embedded copy, limits exceeded.
  [[nodiscard]] static Project read(const std::string& path);
  //! Same from a stream; relative paths are resolved against \p folder.
  [[nodiscard]] static Project read(std::istream& in, const std::string& sourceName, const std::string& folder);
  //! Writes \p project to \p path atomically (the old file stays intact on any failure). Record and load
  //! test paths are written relative to the project's folder; with \p embedRecords each record is also
  //! embedded (used when the referenced file is missing). Throws std::runtime_error.
  static void write(const Project& project, const std::string& path, bool embedRecords = true);

  //! One element of the file's "blows" array as write() stores it (record path relative to \p folder,
  //! markers, conditioning, notes, embedment, solutions; with \p embedRecord the record's CSV text), for
  //! stores that keep blows apart from a project file (the site database).
  [[nodiscard]] static nlohmann::json blowToJson(const ProjectBlow& blow, const std::string& folder, bool embedRecord);
  //! The inverse for a blow whose "embedded_record" is the record (the "record" path is kept as provenance
  //! and never read). Throws dm::RecordError naming \p sourceName, \p where and the problem, as read().
  [[nodiscard]] static ProjectBlow blowFromJson(const nlohmann::json& blow, const std::string& sourceName,
                                                const std::string& where, const std::string& folder);
};

}  // namespace dm
