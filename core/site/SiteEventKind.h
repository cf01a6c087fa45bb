#pragma once
//! \file SiteEventKind.h
//! What a testing event of a pile is: the end of initial drive, a restrike, or the beginning of a restrike.

#include <string>

namespace dm {

enum class SiteEventKind { EndOfDrive, Restrike, BeginningOfRestrike };

//! "eod", "restrike" or "bor" (as stored and as the CLI takes them).
std::string toString(SiteEventKind kind);
//! Inverse of toString(); throws std::invalid_argument naming the text and the choices.
SiteEventKind siteEventKindFromString(const std::string& text);
//! "end of drive", "restrike", "beginning of restrike".
std::string describe(SiteEventKind kind);

}  // namespace dm
