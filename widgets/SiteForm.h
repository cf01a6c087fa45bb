#pragma once
//! \file SiteForm.h
//! The site data form (issue #20): site or project name, pile, test date, operator, hammer and gauges,
//! the fields of the report's title block.

#include <array>

#include <QWidget>

#include "project/SiteInfo.h"

class QLineEdit;

namespace dm {

//! One line edit per SiteInfo field. Typing emits edited() with the whole form; setSite() does not.
class SiteForm : public QWidget {
  Q_OBJECT

 public:
  explicit SiteForm(QWidget* parent = nullptr);

  //! Shows \p site; fields that already hold the text keep their cursor.
  void setSite(const SiteInfo& site);
  //! The form's values.
  [[nodiscard]] SiteInfo site() const;
  //! The line edit of field \p i in SiteInfo order (site, pile, test date, operator, hammer, instrument).
  [[nodiscard]] QLineEdit* field(int i) const { return m_fields.at(static_cast<std::size_t>(i)); }
  static constexpr int kFields = 6;

 Q_SIGNALS:
  //! The user changed a field.
  void edited(const dm::SiteInfo& site);

 private:
  std::array<QLineEdit*, kFields> m_fields{};
};

}  // namespace dm
