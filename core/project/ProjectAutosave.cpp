#include "project/ProjectAutosave.h"

#include <filesystem>

#include "project/ProjectFile.h"

namespace dm {

namespace fs = std::filesystem;

ProjectAutosave::ProjectAutosave(std::string projectPath)
    : m_project(std::move(projectPath)), m_recovery(m_project + ".autosave") {}

void ProjectAutosave::save(const Project& project) const { ProjectFile::write(project, m_recovery); }

bool ProjectAutosave::recoveryAvailable() const {
  std::error_code ec;
  if (!fs::is_regular_file(m_recovery, ec)) return false;
  if (!fs::exists(m_project, ec)) return true;
  return fs::last_write_time(m_recovery, ec) >= fs::last_write_time(m_project, ec);
}

std::optional<Project> ProjectAutosave::recover() const {
  std::error_code ec;
  if (!fs::is_regular_file(m_recovery, ec)) return std::nullopt;
  return ProjectFile::read(m_recovery);
}

void ProjectAutosave::discard() const {
  std::error_code ec;
  fs::remove(m_recovery, ec);
}

}  // namespace dm
