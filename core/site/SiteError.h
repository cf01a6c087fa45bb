#pragma once
//! \file SiteError.h
//! The error of the site database: the file and what went wrong (SQLite's own message where it has one).

#include <string>

#include "record/RecordError.h"

namespace dm {

//! Thrown for a site file that cannot be opened, is not a site, is from a newer version, or fails a
//! statement. A RecordError (bad input: the CLI exits with 2), what() reads "FILE: REASON".
class SiteError : public RecordError {
 public:
  SiteError(std::string file, std::string reason) : RecordError(std::move(file), 0, std::move(reason)) {}
};

}  // namespace dm
