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
//! kPreviewLines lines of the selected file.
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

 Q_SIGNALS:
  //! The previewed columns may have changed (file, delimiter, skip or header changed).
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
};

}  // namespace dm
