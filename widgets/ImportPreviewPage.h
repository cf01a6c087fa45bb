#pragma once
//! \file ImportPreviewPage.h
//! Import wizard page 1: the files, the text layout settings of the mapping and a preview table.

#include <QStringList>

#include "record/CsvImport.h"
#include "widgets/ImportPage.h"

class QCheckBox;
class QComboBox;
class QListWidget;
class QSpinBox;
class QTableView;

namespace dm {

class ImportPreviewModel;

//! Files to import and the layout settings CsvImportSpec supports: delimiter (, ; tab blanks), decimal
//! separator, lines to skip before the header/data and whether a header row follows. (CsvImport has no
//! comment-line setting; lines before the data are skipped by count.) The preview shows the first
//! kPreviewLines lines of the selected file. A selected file that cannot be previewed (not text, unreadable) is
//! named in the status line and the page is not complete; Next also checks that every listed file is text.
class ImportPreviewPage : public ImportPage {
  Q_OBJECT

 public:
  static constexpr int kPreviewLines = 20;  //!< lines shown in the preview table

  explicit ImportPreviewPage(QWidget* parent = nullptr);

  //! Replaces the file list and previews the first file.
  void setFiles(const QStringList& files);
  //! Appends files not yet listed.
  void addFiles(const QStringList& files);
  //! The files to import, in list order.
  [[nodiscard]] QStringList files() const;
  //! Previews file \p row of the list.
  void selectFile(int row);
  //! The previewed (selected) file, empty when none.
  [[nodiscard]] QString currentFile() const;
  //! True when the selected file could not be previewed (the status line says why).
  [[nodiscard]] bool hasPreviewError() const { return m_previewError; }

  //! Writes delimiter, decimal separator, skipped lines and header flag into \p spec.
  void applyTo(CsvImportSpec& spec) const;
  //! Shows the layout settings of \p spec and refreshes the preview.
  void load(const CsvImportSpec& spec);

  //! The preview table's model (first lines of the selected file).
  [[nodiscard]] const ImportPreviewModel& previewModel() const { return *m_model; }
  //! Column names from the header row (or "Column k").
  [[nodiscard]] QStringList columnNames() const;
  //! Cells of the first data line.
  [[nodiscard]] QStringList firstDataRow() const;

  bool isComplete() const override;
  //! Refuses Next, naming the file, when a listed file is not a text file.
  bool validatePage() override;

 Q_SIGNALS:
  //! The previewed columns or the layout may have changed (file, delimiter, decimal, skip or header changed).
  void previewChanged();
  //! The "Add files…" button was pressed; the wizard asks its file chooser.
  void addFilesRequested();

 private:
  void refreshPreview();

  QListWidget* m_files;
  QComboBox* m_delimiter;
  QComboBox* m_decimal;
  QSpinBox* m_skip;
  QCheckBox* m_header;
  QTableView* m_table;
  ImportPreviewModel* m_model;
  bool m_previewError = false;
};

}  // namespace dm
