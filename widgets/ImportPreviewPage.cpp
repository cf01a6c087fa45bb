#include "widgets/ImportPreviewPage.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableView>
#include <QVBoxLayout>

#include "record/RecordError.h"
#include "record/TextFileCheck.h"
#include "widgets/ImportPreviewModel.h"

namespace dm {

ImportPreviewPage::ImportPreviewPage(QWidget* parent)
    : ImportPage(parent),
      m_files(new QListWidget(this)),
      m_delimiter(new QComboBox(this)),
      m_decimal(new QComboBox(this)),
      m_skip(new QSpinBox(this)),
      m_header(new QCheckBox(tr("Header row with column names"), this)),
      m_table(new QTableView(this)),
      m_model(new ImportPreviewModel(this)) {
  setTitle(tr("Files and layout"));
  setSubTitle(
      tr("Choose the files (one blow each) and how their text is laid out. Skipped lines are grey, "
         "the header row bold."));
  m_files->setObjectName(QStringLiteral("files"));
  m_files->setMaximumHeight(64);
  auto* add = new QPushButton(tr("Add files…"), this);
  add->setObjectName(QStringLiteral("addFiles"));
  auto* remove = new QPushButton(tr("Remove"), this);
  remove->setObjectName(QStringLiteral("removeFile"));
  auto* fileButtons = new QVBoxLayout;
  fileButtons->addWidget(add);
  fileButtons->addWidget(remove);
  fileButtons->addStretch();
  auto* fileRow = new QHBoxLayout;
  fileRow->addWidget(m_files, 1);
  fileRow->addLayout(fileButtons);

  m_delimiter->setObjectName(QStringLiteral("delimiter"));
  m_delimiter->addItem(tr("Comma ,"), QVariant(int(',')));
  m_delimiter->addItem(tr("Semicolon ;"), QVariant(int(';')));
  m_delimiter->addItem(tr("Tab"), QVariant(int('\t')));
  m_delimiter->addItem(tr("Blanks (any run of spaces and tabs)"), QVariant(int(' ')));
  m_decimal->setObjectName(QStringLiteral("decimal"));
  m_decimal->addItem(tr("Point 1.5"), QVariant(int('.')));
  m_decimal->addItem(tr("Comma 1,5"), QVariant(int(',')));
  m_skip->setObjectName(QStringLiteral("skipLines"));
  m_skip->setRange(0, 1000);
  m_header->setObjectName(QStringLiteral("header"));
  m_header->setChecked(true);
  // Two columns of settings, so that the preview keeps most of the page.
  auto* form = new QGridLayout;
  form->addWidget(new QLabel(tr("Delimiter:"), this), 0, 0);
  form->addWidget(m_delimiter, 0, 1);
  form->addWidget(new QLabel(tr("Decimal separator:"), this), 0, 2);
  form->addWidget(m_decimal, 0, 3);
  form->addWidget(new QLabel(tr("Lines to skip:"), this), 1, 0);
  form->addWidget(m_skip, 1, 1);
  form->addWidget(m_header, 1, 2, 1, 2);
  form->setColumnStretch(1, 1);
  form->setColumnStretch(3, 1);

  m_table->setObjectName(QStringLiteral("preview"));
  m_table->setModel(m_model);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->verticalHeader()->setDefaultSectionSize(20);
  m_table->horizontalHeader()->setDefaultSectionSize(90);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(fileRow);
  layout->addLayout(form);
  layout->addWidget(m_table, 1);
  addStatusLine(layout);

  connect(add, &QPushButton::clicked, this, &ImportPreviewPage::addFilesRequested);
  connect(remove, &QPushButton::clicked, this, [this] {
    delete m_files->takeItem(m_files->currentRow());
    refreshPreview();
    Q_EMIT completeChanged();
  });
  connect(m_files, &QListWidget::currentRowChanged, this, [this] { refreshPreview(); });
  connect(m_delimiter, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { refreshPreview(); });
  connect(m_skip, qOverload<int>(&QSpinBox::valueChanged), this, [this] { refreshPreview(); });
  connect(m_decimal, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { Q_EMIT previewChanged(); });
  connect(m_header, &QCheckBox::toggled, this, [this] { refreshPreview(); });
}

void ImportPreviewPage::setFiles(const QStringList& files) {
  {
    const QSignalBlocker block(m_files);
    m_files->clear();
  }
  addFiles(files);
  selectFile(0);
}

void ImportPreviewPage::addFiles(const QStringList& files) {
  const QStringList present = this->files();
  for (const QString& f : files)
    if (!present.contains(f)) m_files->addItem(f);
  if (m_files->currentRow() < 0 && m_files->count() > 0) m_files->setCurrentRow(0);
  Q_EMIT completeChanged();
}

QStringList ImportPreviewPage::files() const {
  QStringList list;
  for (int i = 0; i < m_files->count(); ++i) list << m_files->item(i)->text();
  return list;
}

void ImportPreviewPage::selectFile(int row) {
  m_files->setCurrentRow(row);
  refreshPreview();
}

void ImportPreviewPage::applyTo(CsvImportSpec& spec) const {
  spec.delimiter = static_cast<char>(m_delimiter->currentData().toInt());
  spec.decimalSeparator = static_cast<char>(m_decimal->currentData().toInt());
  spec.skipLines = m_skip->value();
  spec.hasHeaderRow = m_header->isChecked();
}

void ImportPreviewPage::load(const CsvImportSpec& spec) {
  {
    const QSignalBlocker b1(m_delimiter), b2(m_decimal), b3(m_skip), b4(m_header);
    const int d = m_delimiter->findData(QVariant(int(spec.delimiter)));
    if (d >= 0) m_delimiter->setCurrentIndex(d);
    const int s = m_decimal->findData(QVariant(int(spec.decimalSeparator)));
    if (s >= 0) m_decimal->setCurrentIndex(s);
    m_skip->setValue(spec.skipLines);
    m_header->setChecked(spec.hasHeaderRow);
  }
  refreshPreview();
}

QStringList ImportPreviewPage::columnNames() const { return m_model->columnNames(); }

QStringList ImportPreviewPage::firstDataRow() const { return m_model->firstDataRow(); }

QString ImportPreviewPage::currentFile() const {
  const auto* item = m_files->currentItem();
  return item != nullptr ? item->text() : QString();
}

bool ImportPreviewPage::isComplete() const { return m_files->count() > 0 && !m_previewError; }

bool ImportPreviewPage::validatePage() {
  for (const QString& f : files()) {
    try {
      checkTextFile(f.toStdString());
    } catch (const RecordError& e) {
      setStatus(QString::fromStdString(e.what()), true);
      return false;
    }
  }
  return true;
}

void ImportPreviewPage::refreshPreview() {
  const auto* item = m_files->currentItem();
  std::vector<std::vector<std::string>> lines;
  const bool hadError = m_previewError;
  m_previewError = false;
  if (item != nullptr) {
    try {
      lines =
          previewCsv(item->text().toStdString(), static_cast<char>(m_delimiter->currentData().toInt()), kPreviewLines);
      setStatus(QString(), false);
    } catch (const RecordError& e) {
      m_previewError = true;
      setStatus(QString::fromStdString(e.what()), true);
    }
  }
  m_model->setLines(std::move(lines), m_skip->value(), m_header->isChecked());
  if (hadError != m_previewError) Q_EMIT completeChanged();
  Q_EMIT previewChanged();
}

}  // namespace dm
