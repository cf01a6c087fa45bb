#include "widgets/RecentFiles.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace dm {

namespace {
const QString kKey = QStringLiteral("recentFiles");
}

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), m_menu(menu) { rebuildMenu(); }

QStringList RecentFiles::files() const {
  QStringList list = QSettings().value(kKey).toStringList();
  list.removeAll(QString());
  while (list.size() > kMax) list.removeLast();
  return list;
}

void RecentFiles::add(const QString& path) {
  if (path.isEmpty()) return;
  const QString abs = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
  QStringList list = files();
  list.removeAll(abs);
  list.prepend(abs);
  while (list.size() > kMax) list.removeLast();
  store(list);
}

void RecentFiles::remove(const QString& path) {
  QStringList list = files();
  if (list.removeAll(QDir::cleanPath(QFileInfo(path).absoluteFilePath())) + list.removeAll(path) > 0) store(list);
}

void RecentFiles::clear() { store({}); }

void RecentFiles::store(const QStringList& list) {
  QSettings().setValue(kKey, list);
  rebuildMenu();
  Q_EMIT changed();
}

void RecentFiles::rebuildMenu() {
  if (!m_menu) return;
  m_menu->clear();
  const QStringList list = files();
  for (int k = 0; k < list.size(); ++k) {
    const QString path = list[k];
    // &1 ... &9, then 1&0: keyboard access to the first ten.
    const QString number = k < 9 ? QStringLiteral("&%1").arg(k + 1) : QStringLiteral("1&0");
    // The folder too (issue #20): piles of one site often have records of the same name in several folders.
    const QFileInfo info(path);
    QAction* a = m_menu->addAction(QStringLiteral("%1  %2  \u2014  %3")
                                       .arg(number, info.fileName(), QDir::toNativeSeparators(info.absolutePath())));
    a->setToolTip(path);
    a->setStatusTip(path);
    a->setData(path);
    connect(a, &QAction::triggered, this, [this, path] { Q_EMIT openRequested(path); });
  }
  if (!list.isEmpty()) m_menu->addSeparator();
  QAction* clearAction = m_menu->addAction(QStringLiteral("&Clear list"));
  clearAction->setEnabled(!list.isEmpty());
  connect(clearAction, &QAction::triggered, this, &RecentFiles::clear);
  m_menu->setEnabled(!list.isEmpty());
}

}  // namespace dm
