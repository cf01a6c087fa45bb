#pragma once
//! \file ProjectAutosave.h
//! The recovery file of a project: written periodically (atomically) next to the project as
//! `<project>.autosave`, offered on the next start when it is newer than the project, removed after a
//! normal save or close.

#include <optional>
#include <string>

#include "project/Project.h"

namespace dm {

class ProjectAutosave {
 public:
  //! \p projectPath is the project's own file (it may not exist yet for a new project).
  explicit ProjectAutosave(std::string projectPath);

  //! `<project>.autosave`.
  [[nodiscard]] const std::string& recoveryPath() const { return m_recovery; }
  //! Writes \p project to the recovery file atomically (a crash leaves the previous recovery file).
  //! Throws std::runtime_error when the folder is not writable.
  void save(const Project& project) const;
  //! True when a recovery file exists that is newer than the project file (or there is no project file).
  [[nodiscard]] bool recoveryAvailable() const;
  //! Reads the recovery file; nullopt when there is none. Throws dm::RecordError when it is unreadable.
  [[nodiscard]] std::optional<Project> recover() const;
  //! Removes the recovery file (after a normal save or close). Missing is fine.
  void discard() const;

 private:
  std::string m_project;
  std::string m_recovery;
};

}  // namespace dm
