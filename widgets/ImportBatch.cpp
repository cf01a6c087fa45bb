#include "widgets/ImportBatch.h"

#include <stdexcept>

#include <QFileInfo>

#include "record/RecordError.h"

namespace dm {

std::vector<ImportedBlow> importAll(const QStringList& files, const CsvImportSpec& spec, QString* error) {
  const auto fail = [error](const QString& message) {
    if (error != nullptr) *error = message;
    return std::vector<ImportedBlow>{};
  };
  if (files.isEmpty()) return fail(QStringLiteral("no files to import"));
  try {
    spec.validate();
  } catch (const std::invalid_argument& e) {
    return fail(QStringLiteral("mapping: ") + QString::fromStdString(e.what()));
  }
  std::vector<ImportedBlow> blows;
  blows.reserve(static_cast<std::size_t>(files.size()));
  for (const QString& file : files) {
    try {
      ImportedBlow b{file, importCsv(file.toStdString(), spec)};
      // Several files under one mapping would otherwise all carry the same name and blow id.
      const std::string base = QFileInfo(file).completeBaseName().toStdString();
      if (files.size() > 1 || b.record.blow.empty()) b.record.blow = base;
      if (files.size() > 1 || b.record.name.empty()) b.record.name = base;
      blows.push_back(std::move(b));
    } catch (const RecordError& e) {
      return fail(QString::fromStdString(e.what()));
    } catch (const std::exception& e) {  // e.g. std::bad_alloc or a pile the record refuses
      return fail(file + QStringLiteral(": ") + QString::fromStdString(e.what()));
    }
  }
  if (error != nullptr) error->clear();
  return blows;
}

}  // namespace dm
