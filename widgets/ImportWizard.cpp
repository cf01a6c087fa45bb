#include "widgets/ImportWizard.h"

#include <stdexcept>

#include <QAbstractButton>

#include "common/AtomicFile.h"
#include "record/CsvAutodetection.h"
#include "record/CsvImportSpecJson.h"
#include "record/RecordError.h"
#include "widgets/ImportColumnsPage.h"
#include "widgets/ImportPilePage.h"
#include "widgets/ImportPreviewPage.h"

namespace dm {

namespace {
constexpr QWizard::WizardButton kSaveButton = QWizard::CustomButton1;
constexpr QWizard::WizardButton kLoadButton = QWizard::CustomButton2;
}  // namespace

ImportWizard::ImportWizard(QWidget* parent)
    : QWizard(parent),
      m_preview(new ImportPreviewPage(this)),
      m_columns(new ImportColumnsPage(this)),
      m_pile(new ImportPilePage(this)) {
  setWindowTitle(tr("Import CSV/ASCII records"));
  setObjectName(QStringLiteral("importWizard"));
  setWizardStyle(QWizard::ClassicStyle);
  addPage(m_preview);
  addPage(m_columns);
  addPage(m_pile);
  setOption(QWizard::HaveCustomButton1, true);
  setOption(QWizard::HaveCustomButton2, true);
  setButtonText(kSaveButton, tr("Save mapping…"));
  setButtonText(kLoadButton, tr("Load mapping…"));
  setButtonLayout({kLoadButton, kSaveButton, QWizard::Stretch, QWizard::BackButton, QWizard::NextButton,
                   QWizard::FinishButton, QWizard::CancelButton});
  button(kSaveButton)->setEnabled(false);
  button(kLoadButton)->setEnabled(false);
  setButtonText(QWizard::FinishButton, tr("Import"));
  resize(820, 640);

  connect(m_preview, &ImportPreviewPage::previewChanged, this, [this] {
    m_columns->setColumns(m_preview->columnNames(), m_preview->firstDataRow());
    CsvImportSpec layout;
    m_preview->applyTo(layout);
    m_columns->setPreviewSource(m_preview->hasPreviewError() ? QString() : m_preview->currentFile(), layout);
  });
  connect(m_preview, &ImportPreviewPage::addFilesRequested, this, [this] {
    if (!m_fileChooser) return;
    const bool wasEmpty = m_preview->files().isEmpty();
    m_preview->addFiles(m_fileChooser(this));
    if (wasEmpty && !m_preview->files().isEmpty() && !m_specLoaded) autodetect();
  });
  connect(this, &QWizard::customButtonClicked, this, &ImportWizard::onCustomButton);
}

ImportWizard::~ImportWizard() = default;

void ImportWizard::setFileChooser(FileChooser chooser) { m_fileChooser = std::move(chooser); }

void ImportWizard::setMappingChooser(MappingChooser chooser) {
  m_mappingChooser = std::move(chooser);
  button(kSaveButton)->setEnabled(static_cast<bool>(m_mappingChooser));
  button(kLoadButton)->setEnabled(static_cast<bool>(m_mappingChooser));
}

void ImportWizard::setFiles(const QStringList& files) {
  m_preview->setFiles(files);
  if (!files.isEmpty() && !m_specLoaded) autodetect();
}

bool ImportWizard::autodetect() {
  const QString file = m_preview->currentFile();
  if (file.isEmpty() || m_preview->hasPreviewError()) return false;  // the status line names the problem
  CsvAutodetection found;
  try {
    found = autodetectCsv(file.toStdString());
  } catch (const RecordError& e) {
    m_preview->setStatus(tr("Layout not detected: %1. Set it by hand.").arg(QString::fromStdString(e.what())), false);
    return false;
  }
  m_preview->load(found.spec);  // refreshes the preview, hence the column rows, before the roles are set
  m_columns->load(found.spec);
  QStringList notes;
  for (const std::string& n : found.notes) notes << QString::fromStdString(n);
  m_preview->setStatus(tr("Detected: %1.").arg(notes.join(QStringLiteral("; "))), false);
  return true;
}

QStringList ImportWizard::files() const { return m_preview->files(); }

bool ImportWizard::buildSpec(CsvImportSpec& spec, QString* error) const {
  CsvImportSpec s;
  m_preview->applyTo(s);
  if (!m_columns->applyTo(s, error) || !m_pile->applyTo(s, error)) return false;
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
  spec = std::move(s);
  return true;
}

void ImportWizard::setSpec(const CsvImportSpec& spec) {
  m_specLoaded = true;
  m_preview->load(spec);  // refreshes the preview, hence the column rows, before the roles are set
  m_columns->load(spec);
  m_pile->load(spec);
}

bool ImportWizard::saveMapping(const QString& path, QString* error) {
  CsvImportSpec spec;
  QString why;
  if (!buildSpec(spec, &why)) {
    if (error != nullptr) *error = tr("mapping not saved: %1").arg(why);
    return false;
  }
  try {
    const std::string text = importSpecToJson(spec).dump(2) + "\n";
    writeFileAtomically(path.toStdString(), [&text](std::ostream& out) { out << text; });
  } catch (const std::exception& e) {
    if (error != nullptr) *error = tr("%1: cannot save the mapping: %2").arg(path, QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool ImportWizard::loadMapping(const QString& path, QString* error) {
  try {
    setSpec(readImportSpec(path.toStdString()));
  } catch (const RecordError& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

bool ImportWizard::runImport(QString* error) {
  m_blows.clear();
  CsvImportSpec spec;
  QString why;
  if (!buildSpec(spec, &why)) {
    if (error != nullptr) *error = tr("mapping: %1").arg(why);
    return false;
  }
  m_blows = importAll(files(), spec, &why);
  if (m_blows.empty() && error != nullptr) *error = why;
  return !m_blows.empty();
}

bool ImportWizard::validateCurrentPage() {
  if (currentPage() == m_columns) {
    CsvImportSpec s;
    QString error;
    const bool ok = m_columns->applyTo(s, &error);
    m_columns->setStatus(ok ? QString() : error, !ok);
    return ok;
  }
  if (currentPage() != m_pile) return QWizard::validateCurrentPage();
  QString error;
  if (!runImport(&error)) {
    m_pile->setStatus(error, true);
    return false;
  }
  return true;
}

void ImportWizard::showStatus(const QString& text, bool isError) {
  if (auto* page = qobject_cast<ImportPage*>(currentPage())) page->setStatus(text, isError);
}

void ImportWizard::onCustomButton(int which) {
  if (!m_mappingChooser) return;
  const bool save = which == kSaveButton;
  const QString path = m_mappingChooser(this, save);
  if (path.isEmpty()) return;
  QString error;
  const bool ok = save ? saveMapping(path, &error) : loadMapping(path, &error);
  showStatus(ok ? (save ? tr("Mapping saved to %1").arg(path) : tr("Mapping loaded from %1").arg(path)) : error, !ok);
}

}  // namespace dm
