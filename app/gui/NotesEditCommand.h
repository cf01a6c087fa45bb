#pragma once
//! \file NotesEditCommand.h
//! One undoable edit of the project's notes or of one blow's notes; a typing burst is one step.

#include <chrono>
#include <string>

#include <QUndoCommand>

namespace dm {

class ProjectDocument;

//! Keeps the notes before and after. Edits of the same notes merge while they come less than
//! kBurst apart (one typing burst, one undo step); merged back to where it started, the step is obsolete.
class NotesEditCommand : public QUndoCommand {
 public:
  static constexpr int kId = 0x4e6f7465;  // "Note"
  //! Longest pause within one typing burst.
  static constexpr std::chrono::milliseconds kBurst{2000};

  //! The notes of the project (\p index -1) or of blow \p index of \p document from \p before to \p after.
  NotesEditCommand(ProjectDocument* document, int index, std::string before, std::string after);

  void undo() override;
  void redo() override;
  [[nodiscard]] int id() const override { return kId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  ProjectDocument* m_document;
  int m_index;
  std::string m_before;
  std::string m_after;
  std::chrono::steady_clock::time_point m_last;  //!< when the last edit of the burst came
};

}  // namespace dm
