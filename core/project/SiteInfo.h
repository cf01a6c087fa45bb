#pragma once
//! \file SiteInfo.h
//! The site data of a project (the report's title block): site, pile, test date, operator, hammer and
//! instrument, as the user typed them. Free text: nothing in it is interpreted.

#include <string>

namespace dm {

//! Site, pile and test of a project (schema 7, the project's "site" object). Empty fields are not given.
struct SiteInfo {
  std::string site;          //!< site or project name
  std::string pile;          //!< pile name or number
  std::string testDate;      //!< date of the test, as typed (e.g. 2026-03-14)
  std::string operatorName;  //!< who tested ("operator" in the file)
  std::string hammer;        //!< hammer (make, model, ram weight)
  std::string instrument;    //!< gauges and acquisition instrument

  //! No field is given.
  [[nodiscard]] bool empty() const {
    return site.empty() && pile.empty() && testDate.empty() && operatorName.empty() && hammer.empty() &&
           instrument.empty();
  }
  friend bool operator==(const SiteInfo&, const SiteInfo&) = default;
};

}  // namespace dm
