#pragma once
//! \file ProjectDocument.h
//! The document of the workstation (LabPlot's and Avogadro's document-centred design): the project, the
//! blow shown with its conditioned signals, the field load test, and the one QUndoStack through which
//! every edit goes. Controllers and views observe it; none of them keeps a copy of its state.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>

#include "BlowState.h"
#include "ProjectSettings.h"
#include "match/BlowMatcher.h"
#include "project/Project.h"
#include "record/BlowSignals.h"

class QUndoStack;

namespace dm {

class SiteSession;

//! Owns the project being edited. Opening, starting and saving are not edits: they reset the history or
//! mark the saved state clean. Everything else that changes the project (marker moves, channel switches,
//! t_m, solutions added, renamed, deleted, marked preferred or edited by inspection, model effects, the
//! embedment, imports, units, pile model, load test) is one undo command on undoStack(), and modified()
//! is derived from the stack's clean state. A recovered or imported, never saved project is modified
//! until it is saved (QUndoStack::resetClean).
//!
//! Site mode (openSite()): the project is the one blow of the site shown, loaded on demand in place of
//! the previous one, so that memory does not grow with the site. What the site stores is written to its
//! file at once: a match (not undoable: the history is cleared, as after a save), and the blow's markers,
//! channels, conditioning, notes and embedment after every edit, its undo and its redo (undoable). Edits
//! of solutions by hand (rename, delete, preferred, inspection) are not stored: they alone make the
//! document modified, and the history of a blow ends when another blow is shown.
class ProjectDocument : public QObject {
  Q_OBJECT

 public:
  explicit ProjectDocument(QObject* parent = nullptr);
  ~ProjectDocument() override;

  //! The project as edited.
  [[nodiscard]] const Project& project() const { return m_project; }
  //! The project file (empty: never saved).
  [[nodiscard]] const QString& path() const { return m_path; }
  //! Index of the blow shown (-1: none).
  [[nodiscard]] int currentBlow() const { return m_current; }
  [[nodiscard]] bool hasBlow() const { return m_current >= 0; }
  //! The blow shown; throws std::logic_error when there is none.
  [[nodiscard]] const ProjectBlow& current() const;
  //! The record of the blow shown and its path (empty without a blow).
  [[nodiscard]] const Record& record() const;
  [[nodiscard]] QString recordPath() const;
  //! The conditioning of the blow shown (its markers and channel switches).
  [[nodiscard]] ConditioningParams conditioning() const;
  //! The conditioned signals of the blow shown, with a moved t_m.
  [[nodiscard]] const BlowSignals& blow() const { return m_blow; }
  //! t_m was moved away from the automatic value.
  [[nodiscard]] bool tMaxMoved() const { return tMaxOverride().has_value(); }
  //! The shown solution of blow \p index (its name; empty: none chosen).
  [[nodiscard]] std::string currentSolution(int index) const;
  //! The model effects of solution \p name of blow \p index (empty when it has none).
  [[nodiscard]] ModelEffects effects(int index, const std::string& name) const;
  //! Units, pile model and load test.
  [[nodiscard]] ProjectSettings settings() const;
  [[nodiscard]] units::System unitSystem() const { return m_project.units; }
  [[nodiscard]] const std::optional<LoadTestCurve>& loadTest() const { return m_loadTest; }
  //! The simplified methods of blow \p index (from its last match, else computed on the blow shown).
  [[nodiscard]] std::optional<PhaseSummary> phases(int index);
  //! The history of edits (Edit \u2192 Undo / Redo).
  [[nodiscard]] QUndoStack* undoStack() const { return m_undo; }
  //! Unsaved edits since the last open or save.
  [[nodiscard]] bool modified() const;
  //! The site opened (nullptr: a project or a record is edited).
  [[nodiscard]] const SiteSession* site() const { return m_site.get(); }
  //! Opens the site file \p path and shows the first blow of its first event with blows. False with
  //! \p error naming the file (not a site, a newer schema, no blows, a blow that does not read): the
  //! document is then unchanged.
  bool openSite(const QString& path, QString* error);
  //! Lists the blows of event \p eventId of the site and shows the first. False with \p error (unchanged).
  bool selectSiteEvent(std::int64_t eventId, QString* error);
  //! Shows blow \p row of the event listed: loads that blow alone, in place of the one shown. False with
  //! \p error (unchanged).
  bool showSiteBlow(int row, QString* error);

  //! Makes \p project the document (closing a site) and shows its first blow (its load test is read from its path; one
  //! that cannot be read is reported by loadTestFailed). Clears the history; \p modified (a recovered or
  //! imported project) stays modified until saved. False with \p error when it has no blow or its first
  //! blow cannot be conditioned: the document is then unchanged.
  bool reset(Project project, const QString& path, bool modified, QString* error);
  //! The project was written to \p path as project(): the current state is the saved one.
  void markSaved(const QString& path);
  //! Shows blow \p index (navigation is no edit). False with \p error when it cannot be conditioned.
  bool setCurrentBlow(int index, QString* error);
  //! Chooses the solution shown for the blow shown (a selection, no edit).
  void setCurrentSolution(const std::string& name);

  //! Edits of the blow shown: new markers or channel switches (one undo step titled \p text). The blow's
  //! solutions get the MQ and max D they give on the new signals in the same step (their soil stays), so
  //! no solution shows a quality of signals it no longer matches. False with \p error (nothing changes)
  //! when the record cannot be conditioned with \p params.
  bool setConditioning(const ConditioningParams& params, const QString& text, QString* error);
  //! Moves t_m of the blow shown (undoable); nullopt: back to the automatic t_m.
  void setTMaxVelocity(std::optional<double> t_s);
  //! Replaces the solutions of blow \p index as one undo step \p text (rename, delete, preferred, ...).
  //! \p current names the solution shown afterwards (empty: keep); \p effects replaces the effects of
  //! that solution. Consecutive edits with the same \p mergeKey >= 0 are one step (nudges).
  void editSolutions(int index, std::vector<ProjectSolution> solutions, const QString& text,
                     const std::string& current = {}, const std::optional<ModelEffects>& effects = std::nullopt,
                     int mergeKey = -1);
  //! Fills in what the soil yields for solutions that had no results (migrated files): no edit, the
  //! document stays as modified as it was; resultsFilledIn() tells the views.
  void fillInResults(int index, std::vector<ProjectSolution> solutions);
  //! Adds a finished match of blow \p index as a new solution ("automatic", "thesis routine", ...), shown
  //! at once when that blow is shown; one undo step. Returns its row (-1: no such blow).
  int addMatch(int index, const MatchReport& report);
  //! Adds \p solution (its name made unique) with its model \p effects to blow \p index, shown at once; one
  //! undo step \p text. Returns its row (-1: no such blow).
  int addSolution(int index, ProjectSolution solution, const ModelEffects& effects, const QString& text);
  //! The notes of the project (\p index -1) or of blow \p index (empty for no such blow).
  [[nodiscard]] std::string notes(int index) const;
  //! Sets those notes: one undo step, a typing burst is one (NotesEditCommand).
  void setNotes(int index, const std::string& text);
  //! Sets the site data (site, pile, test date, operator, ...): one undo step per typing burst in a field.
  void setSite(const SiteInfo& site);
  //! Sets the embedment of the blow shown (undoable).
  void setEmbedment(std::optional<double> embedment_m);
  //! Appends \p blows (imported, each conditioned before) and shows the first of them; one undo step.
  void appendBlows(std::vector<ProjectBlow> blows);
  //! Units, pile model, load test: one undo step each.
  void setUnitSystem(units::System system);
  void setPileModel(PileModelKind kind);
  //! Reads a field load test (deltamatch-loadtest CSV). False with \p error (file, line, reason); the
  //! current test is kept.
  bool loadLoadTest(const QString& path, QString* error);

  //! Applies a blow state (BlowEditCommand's undo and redo); \p changes (BlowChange flags) says which
  //! signals to emit.
  void applyBlowState(int index, const BlowState& state, unsigned changes);
  //! The editable state of blow \p index now.
  [[nodiscard]] BlowState blowState(int index) const;
  //! Applies notes and site data (NotesEditCommand's and SiteEditCommand's undo and redo).
  void applyNotes(int index, const std::string& text);
  void applySite(const SiteInfo& site);
  //! Applies settings (SettingsEditCommand's undo and redo).
  void applySettings(const ProjectSettings& settings);
  //! Appends or removes trailing blows (AppendBlowsCommand's redo and undo).
  void insertBlows(const std::vector<ProjectBlow>& blows);
  void removeLastBlows(int count);

 Q_SIGNALS:
  //! A new project was opened or started.
  void projectReset();
  //! Blow \p index is now shown (its signals are in blow()).
  void currentBlowChanged(int index);
  //! The signals of the blow shown changed (markers, channels).
  void signalsChanged();
  //! Only t_m of the blow shown moved (blow().tMaxVelocity_s).
  void tMaxChanged();
  //! The solutions of blow \p index changed (or the one shown).
  void solutionsChanged(int index);
  //! Results were filled in for the solutions of blow \p index (fillInResults).
  void resultsFilledIn(int index);
  //! A match of blow \p index was added as solution \p row.
  void matchAdded(int index, int row);
  //! Blows were added or removed.
  void blowsChanged();
  //! The notes of the project (\p index -1) or of blow \p index changed.
  void notesChanged(int index);
  //! The site data changed.
  void siteChanged();
  //! Units, pile model or load test changed.
  void unitSystemChanged(dm::units::System system);
  void pileModelChanged(dm::PileModelKind kind);
  void loadTestChanged();
  //! The project's load test file could not be read when the project was opened.
  void loadTestFailed(const QString& error);
  //! The modified state or the file changed (for the title).
  void modifiedChanged(bool modified);
  void pathChanged(const QString& path);
  //! A site was opened or closed (site() changed).
  void siteSessionChanged();
  //! The blows listed for the site's event changed: another event, or a result stored.
  void siteBlowsChanged();
  //! \p what was written to the site file; \p error: a write failed (the edit stays in the document).
  void siteWritten(const QString& what);
  void siteWriteFailed(const QString& error);

 private:
  //! Conditions blow \p index with its markers and t_m; throws what condition() throws.
  [[nodiscard]] BlowSignals conditioned(int index, const std::optional<double>& tMax) const;
  [[nodiscard]] std::optional<double> tMaxOverride() const;
  void pushBlowEdit(int index, BlowState after, unsigned changes, const QString& text, int mergeKey = -1);
  void pushSettings(const ProjectSettings& after, const QString& text);
  //! What reset() announces once the new state is in place.
  struct ResetNews {
    units::System oldUnits = units::System::SI;
    PileModelKind oldModel = PileModelKind::Characteristics;
    QString loadTestError;
  };
  //! Checks that \p project's first blow conditions and makes it the document, without a signal.
  std::optional<ResetNews> install(Project project, const QString& path, bool modified, QString* error);
  void announceReset(const ResetNews& news);
  //! Shows blow \p row of \p site (m_site, or a new session adopted on success); \p newList: the site's
  //! event was listed anew.
  bool showBlowOf(std::unique_ptr<SiteSession>& site, int row, QString* error, bool newList);
  //! Site mode, after each edit, undo and redo: the blow's markers to the file; clean again when the
  //! solutions are those the site holds.
  void syncSite();
  void storeSiteSolution(int row);

  Project m_project;
  QString m_path;
  int m_current = -1;
  BlowSignals m_blow;
  std::map<int, double> m_tMax;                                  //!< moved t_m per blow
  std::map<int, std::map<std::string, ModelEffects>> m_effects;  //!< per blow, per solution
  std::map<int, std::string> m_currentSolution;                  //!< per blow
  std::map<int, PhaseSummary> m_phases;                          //!< simplified methods per blow (this session)
  std::optional<LoadTestCurve> m_loadTest;
  QUndoStack* m_undo = nullptr;
  std::unique_ptr<SiteSession> m_site;
  std::vector<ProjectSolution> m_siteSolutions;  //!< the solutions the site holds of the blow shown
  bool m_syncSite = true;                        //!< false while another blow is installed
};

}  // namespace dm
