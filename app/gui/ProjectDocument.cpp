#include "ProjectDocument.h"

#include <exception>
#include <stdexcept>
#include <utility>

#include <QUndoStack>

#include "AppendBlowsCommand.h"
#include "BlowEditCommand.h"
#include "ErrorText.h"
#include "NotesEditCommand.h"
#include "SettingsEditCommand.h"
#include "SiteEditCommand.h"
#include "SiteSession.h"
#include "match/InspectionModel.h"
#include "match/SolutionSignals.h"
#include "record/Conditioning.h"
#include "record/RecordError.h"
#include "site/SiteError.h"
#include "site/SiteEventKind.h"
#include "statics/FieldLoadTestReader.h"
#include "widgets/SolutionListModel.h"

namespace dm {

namespace {

//! The markers and switches of \p params into \p b (ProjectBlow::conditioning() the other way).
void setConditioningOf(ProjectBlow& b, const ConditioningParams& p) {
  b.impactTime_s = p.impactTime_s;
  b.precompression_N = p.precompression_N;
  b.timeShift_s = p.timeShift_s;
  b.useForceChannel = p.useForceChannel;
  b.useMotionChannel = p.useMotionChannel;
  b.zeroLine = p.zeroLine;
  b.finalSet_m = p.finalSet_m;
  b.strainZeroAfterBlow = p.strainZeroAfterBlow;
  b.forceCalibration = p.forceCalibration;
  b.motionCalibration = p.motionCalibration;
}

QString methodName(MatchMethod m) {
  return m == MatchMethod::Thesis ? QStringLiteral("thesis routine") : QStringLiteral("automatic");
}

bool sameVector(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && (a.size() == 0 || (a.array() == b.array()).all());
}

//! The solutions the site holds: what a hand edit (rename, delete, preferred, inspection) changes.
bool sameSolutions(const std::vector<ProjectSolution>& a, const std::vector<ProjectSolution>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const ProjectSolution& x = a[k];
    const ProjectSolution& y = b[k];
    if (x.name != y.name || x.method != y.method || x.preferred != y.preferred || x.hasResults != y.hasResults ||
        x.precompression_N != y.precompression_N || !sameVector(x.soil.ultimate_N, y.soil.ultimate_N) ||
        !sameVector(x.soil.quake_m, y.soil.quake_m) || !sameVector(x.soil.damping_Nspm, y.soil.damping_Nspm))
      return false;
  }
  return true;
}

}  // namespace

ProjectDocument::ProjectDocument(QObject* parent) : QObject(parent), m_undo(new QUndoStack(this)) {
  connect(m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) { Q_EMIT modifiedChanged(!clean); });
  connect(m_undo, &QUndoStack::indexChanged, this, &ProjectDocument::syncSite);
}

ProjectDocument::~ProjectDocument() {
  disconnect(m_undo, nullptr, this, nullptr);  // the stack clears itself when it goes, after the site
}

bool ProjectDocument::modified() const { return hasBlow() && !m_undo->isClean(); }

const ProjectBlow& ProjectDocument::current() const {
  if (m_current < 0) throw std::logic_error("ProjectDocument: no blow shown");
  return m_project.blows[static_cast<std::size_t>(m_current)];
}

const Record& ProjectDocument::record() const {
  static const Record kNone;
  return m_current < 0 ? kNone : current().record;
}

QString ProjectDocument::recordPath() const {
  return m_current < 0 ? QString() : QString::fromStdString(current().recordPath);
}

ConditioningParams ProjectDocument::conditioning() const {
  return m_current < 0 ? ConditioningParams{} : current().conditioning();
}

std::optional<double> ProjectDocument::tMaxOverride() const {
  const auto it = m_tMax.find(m_current);
  return it == m_tMax.end() ? std::nullopt : std::optional<double>(it->second);
}

std::string ProjectDocument::currentSolution(int index) const {
  const auto it = m_currentSolution.find(index);
  return it == m_currentSolution.end() ? std::string() : it->second;
}

ModelEffects ProjectDocument::effects(int index, const std::string& name) const {
  const auto blow = m_effects.find(index);
  if (blow == m_effects.end()) return {};
  const auto it = blow->second.find(name);
  return it == blow->second.end() ? ModelEffects{} : it->second;
}

ProjectSettings ProjectDocument::settings() const {
  ProjectSettings s;
  s.units = m_project.units;
  s.pileModel = m_project.pileModel;
  s.loadTestPath = m_project.loadTestPath;
  s.loadTest = m_loadTest;
  return s;
}

std::optional<PhaseSummary> ProjectDocument::phases(int index) {
  if (const auto it = m_phases.find(index); it != m_phases.end()) return it->second;
  if (index != m_current || m_current < 0) return std::nullopt;
  try {
    return m_phases[index] = simplifiedPhases(m_blow, kDefaultCaseDamping);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

BlowSignals ProjectDocument::conditioned(int index, const std::optional<double>& tMax) const {
  const ProjectBlow& b = m_project.blows.at(static_cast<std::size_t>(index));
  BlowSignals s = condition(b.record, b.conditioning());
  if (tMax) s.tMaxVelocity_s = *tMax;
  return s;
}

std::optional<ProjectDocument::ResetNews> ProjectDocument::install(Project project, const QString& path, bool modified,
                                                                   QString* error) {
  if (project.blows.empty()) {
    if (error) *error = path + QStringLiteral(": the project has no blows");
    return std::nullopt;
  }
  BlowSignals first;
  try {
    const ProjectBlow& b = project.blows.front();
    first = condition(b.record, b.conditioning());
  } catch (const std::exception& e) {
    if (error) *error = recordErrorText(e, QString::fromStdString(project.blows.front().recordPath));
    return std::nullopt;
  }
  ResetNews news;
  std::optional<LoadTestCurve> loadTest;
  if (project.loadTestPath) {
    try {
      loadTest = FieldLoadTestReader().readFile(*project.loadTestPath);
    } catch (const std::exception& e) {
      news.loadTestError = QString::fromStdString(e.what());
      project.loadTestPath.reset();  // a test that was not read is not the project's
    }
  }
  news.oldUnits = m_project.units;
  news.oldModel = m_project.pileModel;
  m_syncSite = false;  // clearing the history is no edit of the blow shown before
  m_project = std::move(project);
  m_path = path;
  m_current = 0;
  m_blow = std::move(first);
  m_tMax.clear();
  m_effects.clear();
  m_currentSolution.clear();
  m_phases.clear();
  m_loadTest = std::move(loadTest);
  m_undo->clear();
  if (modified) m_undo->resetClean();
  m_syncSite = true;
  return news;
}

void ProjectDocument::announceReset(const ResetNews& news) {
  Q_EMIT projectReset();
  Q_EMIT pathChanged(m_path);
  if (m_project.units != news.oldUnits) Q_EMIT unitSystemChanged(m_project.units);
  if (m_project.pileModel != news.oldModel) Q_EMIT pileModelChanged(m_project.pileModel);
  Q_EMIT loadTestChanged();
  Q_EMIT currentBlowChanged(0);
  Q_EMIT modifiedChanged(this->modified());
  if (!news.loadTestError.isEmpty()) Q_EMIT loadTestFailed(news.loadTestError);
}

bool ProjectDocument::reset(Project project, const QString& path, bool modified, QString* error) {
  const std::optional<ResetNews> news = install(std::move(project), path, modified, error);
  if (!news) return false;
  const bool closedSite = m_site != nullptr;
  m_site.reset();
  m_siteSolutions.clear();
  if (closedSite) Q_EMIT siteSessionChanged();
  announceReset(*news);
  return true;
}

bool ProjectDocument::openSite(const QString& path, QString* error) {
  auto site = std::unique_ptr<SiteSession>();
  try {
    site = std::make_unique<SiteSession>(path.toStdString());
    const std::int64_t event = site->firstEventWithBlows();
    if (event == 0)
      throw SiteError(path.toStdString(), "the site has no blows yet (deltamatch-cli site import adds a project)");
    site->selectEvent(event);
  } catch (const std::exception& e) {
    if (error) *error = recordErrorText(e, path);
    return false;
  }
  return showBlowOf(site, 0, error, true);
}

bool ProjectDocument::selectSiteEvent(std::int64_t eventId, QString* error) {
  if (!m_site) {
    if (error) *error = QStringLiteral("no site is open");
    return false;
  }
  const std::int64_t before = m_site->event().id;
  const int row = m_site->row();
  try {
    m_site->selectEvent(eventId);
    if (m_site->blows().empty()) throw SiteError(m_site->path(), "the event has no blows");
    if (showBlowOf(m_site, 0, error, true)) return true;
  } catch (const std::exception& e) {
    if (error) *error = recordErrorText(e, QString::fromStdString(m_site->path()));
  }
  try {
    m_site->selectEvent(before);  // the blow shown is still of that event
  } catch (const std::exception&) {
    // Listed a moment ago; the navigator keeps its rows.
  }
  m_site->setRow(row);
  return false;
}

bool ProjectDocument::showSiteBlow(int row, QString* error) {
  if (!m_site) {
    if (error) *error = QStringLiteral("no site is open");
    return false;
  }
  if (row == m_site->row()) return true;
  return showBlowOf(m_site, row, error, false);
}

bool ProjectDocument::showBlowOf(std::unique_ptr<SiteSession>& site, int row, QString* error, bool newList) {
  SiteBlow loaded;
  try {
    loaded = site->load(row);
  } catch (const std::exception& e) {
    if (error) *error = recordErrorText(e, QString::fromStdString(site->path()));
    return false;
  }
  const bool newSite = &site != &m_site;
  const SiteEvent& event = site->event();
  Project p;
  p.name = site->pileName() + " " + describe(event.kind) + " " + event.dateTime;
  // The display units and pile model are the user's choice for the session; a site starts in its own units.
  p.units = newSite ? site->header().units : m_project.units;
  p.pileModel = m_project.pileModel;
  p.notes = event.notes;
  p.site.site = site->header().name;
  p.site.pile = site->pileName();
  p.site.testDate = event.dateTime;
  p.site.hammer = site->hammer();
  p.blows.push_back(std::move(loaded.blow));
  const std::optional<ResetNews> news = install(std::move(p), QString(), false, error);
  if (!news) return false;
  if (newSite) m_site = std::move(site);
  m_site->setRow(row);
  m_siteSolutions = m_project.blows.front().solutions;
  if (newSite) Q_EMIT siteSessionChanged();
  if (newList) Q_EMIT siteBlowsChanged();
  announceReset(*news);
  return true;
}

void ProjectDocument::syncSite() {
  if (!m_site || !m_syncSite || m_current < 0) return;
  try {
    m_site->updateBlow(current());
  } catch (const std::exception& e) {
    Q_EMIT siteWriteFailed(fileErrorText(e, QString::fromStdString(m_site->path())));
    return;
  }
  // Only hand edits of solutions are not in the file: without them there is nothing to save.
  if (sameSolutions(current().solutions, m_siteSolutions) && !m_undo->isClean()) m_undo->setClean();
}

void ProjectDocument::storeSiteSolution(int row) {
  const ProjectBlow& b = current();
  try {
    m_site->addSolution(b.solutions.at(static_cast<std::size_t>(row)), b.record.pile);
  } catch (const std::exception& e) {
    Q_EMIT siteWriteFailed(fileErrorText(e, QString::fromStdString(m_site->path())));
    return;
  }
  m_siteSolutions = b.solutions;
  // Stored at once and not undoable (an undo would leave the file and the document apart), as after a save.
  m_syncSite = false;
  m_undo->clear();
  m_syncSite = true;
  Q_EMIT modifiedChanged(modified());
  Q_EMIT siteBlowsChanged();
  Q_EMIT siteWritten(QStringLiteral("Match stored in %1 (pile %2, blow %3)")
                         .arg(QString::fromStdString(m_site->path()), QString::fromStdString(m_site->pileName()))
                         .arg(m_site->blows().at(static_cast<std::size_t>(m_site->row())).number));
}

void ProjectDocument::markSaved(const QString& path) {
  m_path = path;
  m_undo->setClean();
  Q_EMIT pathChanged(m_path);
  Q_EMIT modifiedChanged(false);
}

bool ProjectDocument::setCurrentBlow(int index, QString* error) {
  if (index < 0 || index >= static_cast<int>(m_project.blows.size())) {
    if (error) *error = QStringLiteral("no blow %1 in the project").arg(index + 1);
    return false;
  }
  if (index == m_current) return true;
  const auto tMax = m_tMax.find(index);
  try {
    m_blow = conditioned(index, tMax == m_tMax.end() ? std::nullopt : std::optional<double>(tMax->second));
  } catch (const std::exception& e) {
    if (error)
      *error = recordErrorText(e, QString::fromStdString(m_project.blows[static_cast<std::size_t>(index)].recordPath));
    return false;
  }
  m_current = index;
  Q_EMIT currentBlowChanged(index);
  return true;
}

void ProjectDocument::setCurrentSolution(const std::string& name) {
  if (m_current >= 0) m_currentSolution[m_current] = name;
}

BlowState ProjectDocument::blowState(int index) const {
  BlowState s;
  const ProjectBlow& b = m_project.blows.at(static_cast<std::size_t>(index));
  // Everything but the record, which no edit changes.
  s.blow.recordPath = b.recordPath;
  s.blow.fromEmbeddedCopy = b.fromEmbeddedCopy;
  setConditioningOf(s.blow, b.conditioning());
  s.blow.solutions = b.solutions;
  s.blow.notes = b.notes;
  s.blow.embedment_m = b.embedment_m;
  if (const auto it = m_tMax.find(index); it != m_tMax.end()) s.tMaxVelocity_s = it->second;
  if (const auto it = m_effects.find(index); it != m_effects.end()) s.effects = it->second;
  s.currentSolution = currentSolution(index);
  return s;
}

void ProjectDocument::applyBlowState(int index, const BlowState& state, unsigned changes) {
  if (index < 0 || index >= static_cast<int>(m_project.blows.size())) return;
  ProjectBlow& b = m_project.blows[static_cast<std::size_t>(index)];
  Record record = std::move(b.record);
  b = state.blow;
  b.record = std::move(record);
  if (state.tMaxVelocity_s)
    m_tMax[index] = *state.tMaxVelocity_s;
  else
    m_tMax.erase(index);
  m_effects[index] = state.effects;
  m_currentSolution[index] = state.currentSolution;
  if ((changes & kMarkers) != 0U) m_phases.erase(index);
  if ((changes & (kMarkers | kTMax)) != 0U && index == m_current) {
    try {
      m_blow = conditioned(index, state.tMaxVelocity_s);
    } catch (const std::exception&) {
      // Every state on the stack was conditioned before it was pushed; keep the signals shown.
    }
    if ((changes & kMarkers) != 0U)
      Q_EMIT signalsChanged();
    else
      Q_EMIT tMaxChanged();
  }
  if ((changes & kSolutions) != 0U) Q_EMIT solutionsChanged(index);
}

void ProjectDocument::pushBlowEdit(int index, BlowState after, unsigned changes, const QString& text, int mergeKey) {
  m_undo->push(new BlowEditCommand(this, index, blowState(index), std::move(after), changes, text, mergeKey));
}

bool ProjectDocument::setConditioning(const ConditioningParams& params, const QString& text, QString* error) {
  if (m_current < 0) {
    if (error) *error = QStringLiteral("no blow shown");
    return false;
  }
  BlowState after = blowState(m_current);
  setConditioningOf(after.blow, params);
  after.tMaxVelocity_s.reset();  // t_m is found again on the new impact axis
  BlowSignals conditionedBlow;
  try {
    conditionedBlow = condition(current().record, after.blow.conditioning());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  for (ProjectSolution& s : after.blow.solutions) {
    if (!s.hasResults) continue;
    try {
      const ModelEffects fx = effects(m_current, s.name);
      if (fx.empty()) {
        const SolutionSignals sig = simulateSolution(conditionedBlow, s, forwardParamsOf(s));
        s.quality = sig.quality;
        s.maxDamping_N = sig.maxDamping_N.sum();
      } else {  // with its effects, as the editor analyses it
        InspectionModelParams ip;
        ip.forward = forwardParamsOf(s);
        InspectionModel model(conditionedBlow, s.soil, s.precompression_N, ip);
        model.setEffects(fx);
        s.quality = model.quality();
        s.maxDamping_N = model.maxDamping().sum();
      }
    } catch (const std::exception&) {
      s.hasResults = false;  // evaluated again where it is shown, which says why it cannot be
    }
  }
  pushBlowEdit(m_current, std::move(after), kMarkers | kSolutions, text);
  return true;
}

void ProjectDocument::setTMaxVelocity(std::optional<double> t_s) {
  if (m_current < 0) return;
  BlowState after = blowState(m_current);
  if (after.tMaxVelocity_s == t_s) return;
  after.tMaxVelocity_s = t_s;
  pushBlowEdit(m_current, std::move(after), kTMax, t_s ? QStringLiteral("Move t_m") : QStringLiteral("Reset t_m"));
}

void ProjectDocument::editSolutions(int index, std::vector<ProjectSolution> solutions, const QString& text,
                                    const std::string& current, const std::optional<ModelEffects>& effects,
                                    int mergeKey) {
  if (index < 0 || index >= static_cast<int>(m_project.blows.size())) return;
  BlowState after = blowState(index);
  after.blow.solutions = std::move(solutions);
  if (!current.empty()) after.currentSolution = current;
  if (effects && !after.currentSolution.empty()) after.effects[after.currentSolution] = *effects;
  pushBlowEdit(index, std::move(after), kSolutions, text, mergeKey);
}

void ProjectDocument::fillInResults(int index, std::vector<ProjectSolution> solutions) {
  if (index < 0 || index >= static_cast<int>(m_project.blows.size())) return;
  m_project.blows[static_cast<std::size_t>(index)].solutions = std::move(solutions);
  Q_EMIT resultsFilledIn(index);
}

int ProjectDocument::addMatch(int index, const MatchReport& report) {
  if (index < 0 || index >= static_cast<int>(m_project.blows.size())) return -1;
  m_phases[index] = report.phases;
  ProjectSolution s;
  static_cast<Solution&>(s) = report.solution;
  s.method = toString(report.method);
  s.name = methodName(report.method).toStdString();
  s.hasResults = true;
  const int row = addSolution(index, std::move(s), report.effects,
                              QStringLiteral("Match (%1)").arg(QString::fromLatin1(toString(report.method))));
  if (m_site && index == m_current && row >= 0) storeSiteSolution(row);
  Q_EMIT matchAdded(index, row);
  return row;
}

int ProjectDocument::addSolution(int index, ProjectSolution solution, const ModelEffects& effects,
                                 const QString& text) {
  if (index < 0 || index >= static_cast<int>(m_project.blows.size())) return -1;
  SolutionListModel list;  // the one naming and preferred rule: "automatic", "automatic 2", ...
  list.setSolutions(m_project.blows[static_cast<std::size_t>(index)].solutions);
  const int row = list.append(std::move(solution));
  const std::string name = list.solutions()[static_cast<std::size_t>(row)].name;
  editSolutions(index, list.solutions(), text, name, effects);
  return row;
}

void ProjectDocument::setEmbedment(std::optional<double> embedment_m) {
  if (m_current < 0 || current().embedment_m == embedment_m) return;
  BlowState after = blowState(m_current);
  after.blow.embedment_m = embedment_m;
  pushBlowEdit(m_current, std::move(after), kEmbedment, QStringLiteral("Set embedment"));
}

std::string ProjectDocument::notes(int index) const {
  if (index < 0) return m_project.notes;
  return index < static_cast<int>(m_project.blows.size()) ? m_project.blows[static_cast<std::size_t>(index)].notes
                                                          : std::string();
}

void ProjectDocument::setNotes(int index, const std::string& text) {
  if (index >= static_cast<int>(m_project.blows.size())) return;
  if (const std::string before = notes(index); before != text)
    m_undo->push(new NotesEditCommand(this, index, before, text));
}

void ProjectDocument::applyNotes(int index, const std::string& text) {
  if (index < 0)
    m_project.notes = text;
  else if (index < static_cast<int>(m_project.blows.size()))
    m_project.blows[static_cast<std::size_t>(index)].notes = text;
  else
    return;
  Q_EMIT notesChanged(index);
}

void ProjectDocument::setSite(const SiteInfo& site) {
  if (site != m_project.site) m_undo->push(new SiteEditCommand(this, m_project.site, site));
}

void ProjectDocument::applySite(const SiteInfo& site) {
  m_project.site = site;
  Q_EMIT siteChanged();
}

void ProjectDocument::appendBlows(std::vector<ProjectBlow> blows) {
  if (blows.empty()) return;
  m_undo->push(new AppendBlowsCommand(this, std::move(blows), m_current));
}

void ProjectDocument::insertBlows(const std::vector<ProjectBlow>& blows) {
  for (const ProjectBlow& b : blows) m_project.blows.push_back(b);
  Q_EMIT blowsChanged();
}

void ProjectDocument::removeLastBlows(int count) {
  const int keep = std::max(0, static_cast<int>(m_project.blows.size()) - count);
  m_project.blows.resize(static_cast<std::size_t>(keep));
  m_tMax.erase(m_tMax.lower_bound(keep), m_tMax.end());
  m_effects.erase(m_effects.lower_bound(keep), m_effects.end());
  m_currentSolution.erase(m_currentSolution.lower_bound(keep), m_currentSolution.end());
  m_phases.erase(m_phases.lower_bound(keep), m_phases.end());
  if (m_current >= keep) m_current = -1;  // the caller shows another blow
  Q_EMIT blowsChanged();
}

void ProjectDocument::pushSettings(const ProjectSettings& after, const QString& text) {
  m_undo->push(new SettingsEditCommand(this, settings(), after, text));
}

void ProjectDocument::applySettings(const ProjectSettings& s) {
  const bool units = s.units != m_project.units;
  const bool model = s.pileModel != m_project.pileModel;
  const bool test = s.loadTestPath != m_project.loadTestPath;
  m_project.units = s.units;
  m_project.pileModel = s.pileModel;
  m_project.loadTestPath = s.loadTestPath;
  m_loadTest = s.loadTest;
  if (units) Q_EMIT unitSystemChanged(s.units);
  if (model) Q_EMIT pileModelChanged(s.pileModel);
  if (test) Q_EMIT loadTestChanged();
}

void ProjectDocument::setUnitSystem(units::System system) {
  if (system == m_project.units) return;
  ProjectSettings after = settings();
  after.units = system;
  if (m_current < 0) {
    applySettings(after);  // no project yet: a view preference, nothing to undo
    return;
  }
  pushSettings(after,
               system == units::System::US ? QStringLiteral("Units: US customary") : QStringLiteral("Units: SI"));
}

void ProjectDocument::setPileModel(PileModelKind kind) {
  if (kind == m_project.pileModel) return;
  ProjectSettings after = settings();
  after.pileModel = kind;
  if (m_current < 0) {
    applySettings(after);
    return;
  }
  pushSettings(after, QStringLiteral("Pile model: %1").arg(QString::fromLatin1(toString(kind))));
}

bool ProjectDocument::loadLoadTest(const QString& path, QString* error) {
  ProjectSettings after = settings();
  try {
    after.loadTest = FieldLoadTestReader().readFile(path.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = fileErrorText(e, path);
    return false;
  }
  after.loadTestPath = path.toStdString();
  if (m_current < 0) {
    applySettings(after);
    Q_EMIT loadTestChanged();
    return true;
  }
  const bool samePath = after.loadTestPath == m_project.loadTestPath;
  pushSettings(after, QStringLiteral("Load field test"));
  if (samePath) Q_EMIT loadTestChanged();  // the same file read again: its curve may be new
  return true;
}

}  // namespace dm
