#include "site/SiteEventKind.h"

#include <stdexcept>

namespace dm {

std::string toString(SiteEventKind kind) {
  switch (kind) {
    case SiteEventKind::EndOfDrive:
      return "eod";
    case SiteEventKind::Restrike:
      return "restrike";
    case SiteEventKind::BeginningOfRestrike:
      return "bor";
  }
  return "eod";
}

SiteEventKind siteEventKindFromString(const std::string& text) {
  if (text == "eod") return SiteEventKind::EndOfDrive;
  if (text == "restrike") return SiteEventKind::Restrike;
  if (text == "bor") return SiteEventKind::BeginningOfRestrike;
  throw std::invalid_argument("unknown event kind \"" + text + "\" (expected eod, restrike or bor)");
}

std::string describe(SiteEventKind kind) {
  switch (kind) {
    case SiteEventKind::EndOfDrive:
      return "end of drive";
    case SiteEventKind::Restrike:
      return "restrike";
    case SiteEventKind::BeginningOfRestrike:
      return "beginning of restrike";
  }
  return "end of drive";
}

}  // namespace dm
