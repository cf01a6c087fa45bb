#include "widgets/SiteForm.h"

#include <QFormLayout>
#include <QLineEdit>

namespace dm {

SiteForm::SiteForm(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);  // a narrow dock puts the field below its label
  const std::array<std::pair<const char*, const char*>, kFields> labels{{
      {"siteField", "Site / project:"},
      {"pileField", "Pile:"},
      {"testDateField", "Test date:"},
      {"operatorField", "Operator:"},
      {"hammerField", "Hammer:"},
      {"instrumentField", "Gauges / instrument:"},
  }};
  for (int i = 0; i < kFields; ++i) {
    auto* edit = new QLineEdit;
    edit->setMinimumWidth(140);  // room for a site name or a date
    edit->setObjectName(QLatin1String(labels[static_cast<std::size_t>(i)].first));
    if (i == 2) edit->setPlaceholderText(QStringLiteral("e.g. 2026-03-14"));
    form->addRow(QString::fromUtf8(labels[static_cast<std::size_t>(i)].second), edit);
    m_fields[static_cast<std::size_t>(i)] = edit;
    connect(edit, &QLineEdit::textEdited, this, [this] { Q_EMIT edited(site()); });
  }
}

void SiteForm::setSite(const SiteInfo& site) {
  const std::array<const std::string*, kFields> values{&site.site,         &site.pile,   &site.testDate,
                                                       &site.operatorName, &site.hammer, &site.instrument};
  for (int i = 0; i < kFields; ++i) {
    const QString text = QString::fromStdString(*values[static_cast<std::size_t>(i)]);
    QLineEdit* edit = m_fields[static_cast<std::size_t>(i)];
    if (edit->text() != text) edit->setText(text);  // setText emits no textEdited
  }
}

SiteInfo SiteForm::site() const {
  const auto text = [this](int i) { return m_fields[static_cast<std::size_t>(i)]->text().toStdString(); };
  SiteInfo s;
  s.site = text(0);
  s.pile = text(1);
  s.testDate = text(2);
  s.operatorName = text(3);
  s.hammer = text(4);
  s.instrument = text(5);
  return s;
}

}  // namespace dm
