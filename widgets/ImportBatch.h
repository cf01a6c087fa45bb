#pragma once
//! \file ImportBatch.h
//! All-or-nothing import of several generic CSV files with one mapping (the import wizard's Finish).

#include <vector>

#include <QString>
#include <QStringList>

#include "record/CsvImport.h"
#include "record/Record.h"

namespace dm {

//! One imported blow: the file it came from and its record. CsvImport reads one blow per file.
struct ImportedBlow {
  QString file;   //!< path as given to importAll()
  Record record;  //!< SI channels and the mapping's pile (see importAll() for name and blow id)
};

//! Imports every file of \p files with \p spec, in order. All or nothing: on the first error it returns
//! an empty list and sets \p error (if given) to the engine's "FILE:LINE: REASON" (dm::RecordError) or
//! "mapping: REASON" for an invalid spec, so the caller's project is left untouched. One file keeps the
//! spec's name and blow id; with several files (or an empty spec value) name and blow id are the file's base
//! name, so that the blows of one batch stay distinguishable.
std::vector<ImportedBlow> importAll(const QStringList& files, const CsvImportSpec& spec, QString* error = nullptr);

}  // namespace dm
