#pragma once
//! \file ImportWizard.h
//! The generic CSV/ASCII import wizard (issue #4 §1): files and layout, columns, pile; several files at once.

#include <functional>
#include <vector>

#include <QString>
#include <QStringList>
#include <QWizard>

#include "record/CsvImport.h"
#include "widgets/ImportBatch.h"

namespace dm {

class ImportColumnsPage;
class ImportPilePage;
class ImportPreviewPage;

//! Three pages (ImportPreviewPage, ImportColumnsPage, ImportPilePage) build a dm::CsvImportSpec. When files are
//! set or added to an empty list, the layout and the column roles and units of the first one are guessed
//! (dm::autodetectCsv) and shown on the pages, where the user can change them (not after a mapping was loaded or
//! set: that mapping is kept); the pile is not guessed. Finish
//! imports every listed file with it, all or nothing (importAll()); on an error the wizard stays open and the
//! pile page shows "FILE:LINE: REASON". "Save mapping…" / "Load mapping…" write and read the mapping JSON
//! (CsvImportSpecJson, atomic write). The wizard never opens a file dialog itself: paths come from the
//! choosers set with setFileChooser() and setMappingChooser() (see useImportFileDialogs() for the app's
//! QFileDialog ones), so tests can drive every button with fixed paths.
class ImportWizard : public QWizard {
  Q_OBJECT

 public:
  //! Returns the files to add ("Add files…"); empty = cancelled.
  using FileChooser = std::function<QStringList(QWidget* parent)>;
  //! Returns a mapping path to write (\p save) or read; empty = cancelled.
  using MappingChooser = std::function<QString(QWidget* parent, bool save)>;

  explicit ImportWizard(QWidget* parent = nullptr);
  ~ImportWizard() override;

  //! Sets the chooser behind "Add files…" (none: the button does nothing).
  void setFileChooser(FileChooser chooser);
  //! Sets the chooser behind "Save mapping…" and "Load mapping…" (none: the buttons are disabled).
  void setMappingChooser(MappingChooser chooser);

  //! Replaces the list of files to import and guesses the mapping of the first one (autodetect()) unless a
  //! mapping was loaded or set.
  void setFiles(const QStringList& files);
  //! Guesses layout, roles and units of the previewed file and shows them (the pile page is unchanged); the
  //! preview page's status line says what was detected or why nothing was. False when nothing was detected.
  bool autodetect();
  //! The files to import.
  [[nodiscard]] QStringList files() const;

  //! The mapping of all pages. False with \p error set if an entry is incomplete or the spec is invalid.
  bool buildSpec(CsvImportSpec& spec, QString* error) const;
  //! Shows \p spec on all pages.
  void setSpec(const CsvImportSpec& spec);

  //! Writes the current mapping as JSON to \p path atomically. False with \p error set on failure (the
  //! file is then unchanged). A pile of several segments is written as a "segments" list.
  bool saveMapping(const QString& path, QString* error);
  //! Reads a mapping JSON from \p path and shows it. False with \p error ("FILE: REASON") on failure (the
  //! pages are then unchanged).
  bool loadMapping(const QString& path, QString* error);

  //! Imports all files with the current mapping (as Finish does). False with \p error set, and no blows,
  //! on any error.
  bool runImport(QString* error);
  //! The blows of the last successful runImport() (or Finish), one per file in list order.
  [[nodiscard]] const std::vector<ImportedBlow>& importedBlows() const { return m_blows; }

  //! The pages, for tests and the app.
  [[nodiscard]] ImportPreviewPage* previewPage() const { return m_preview; }
  [[nodiscard]] ImportColumnsPage* columnsPage() const { return m_columns; }
  [[nodiscard]] ImportPilePage* pilePage() const { return m_pile; }

  bool validateCurrentPage() override;

 private:
  void showStatus(const QString& text, bool isError);
  void onCustomButton(int which);

  ImportPreviewPage* m_preview;
  ImportColumnsPage* m_columns;
  ImportPilePage* m_pile;
  FileChooser m_fileChooser;
  MappingChooser m_mappingChooser;
  std::vector<ImportedBlow> m_blows;
  bool m_specLoaded = false;  //!< a mapping was loaded or set: files added later keep it
};

//! Sets QFileDialog choosers on \p wizard (the app's only file dialogs of the import).
void useImportFileDialogs(ImportWizard& wizard);

}  // namespace dm
