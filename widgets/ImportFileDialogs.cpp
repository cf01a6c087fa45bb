// The import wizard's QFileDialog choosers, kept out of ImportWizard so tests never meet a dialog.

#include <QFileDialog>

#include "widgets/ImportWizard.h"

namespace dm {

void useImportFileDialogs(ImportWizard& wizard) {
  wizard.setFileChooser([](QWidget* parent) {
    return QFileDialog::getOpenFileNames(parent, QObject::tr("Files to import"), QString(),
                                         QObject::tr("Text files (*.csv *.txt *.dat *.asc);;All files (*)"));
  });
  wizard.setMappingChooser([](QWidget* parent, bool save) {
    const QString filter = QObject::tr("Import mappings (*.json)");
    return save ? QFileDialog::getSaveFileName(parent, QObject::tr("Save import mapping"), QString(), filter)
                : QFileDialog::getOpenFileName(parent, QObject::tr("Load import mapping"), QString(), filter);
  });
}

}  // namespace dm
