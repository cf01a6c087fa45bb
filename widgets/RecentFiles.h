#pragma once
//! \file RecentFiles.h
//! The recent files list (issue §10) under File → Open recent, kept in QSettings.

#include <QObject>
#include <QString>
#include <QStringList>

class QMenu;

namespace dm {

//! Most recent first, at most kMax entries, stored under the key "recentFiles" of the application's
//! default QSettings (organization and application name of the QCoreApplication; tests point
//! QSettings at a temporary folder). Paths are stored absolute and unique.
class RecentFiles : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMax = 10;  //!< entries kept

  //! The list in the settings; \p menu (may be null) is filled with one action per file and "Clear".
  explicit RecentFiles(QMenu* menu = nullptr, QObject* parent = nullptr);

  //! Puts \p path first (absolute; removed further down; the list is cut at kMax).
  void add(const QString& path);
  //! Removes \p path (e.g. when it no longer opens).
  void remove(const QString& path);
  //! Empties the list.
  void clear();
  //! The list, most recent first.
  [[nodiscard]] QStringList files() const;

 Q_SIGNALS:
  //! The user chose \p path in the menu.
  void openRequested(const QString& path);
  //! The list changed.
  void changed();

 private:
  void store(const QStringList& files);
  void rebuildMenu();

  QMenu* m_menu = nullptr;
};

}  // namespace dm
