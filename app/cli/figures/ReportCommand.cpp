// deltamatch-cli report RECORD...|PROJECT.dmproj --out DIR [--format png,svg,pdf] [--method auto|thesis] [--elements N]
//                    [--size WxH] [--dpi N] [--units si|us] [--load-test FILE] [--date YYYY-MM-DD]
//                    [--project-report]
// Every standard figure in every format plus report.pdf, rendered off-screen by the GUI's views. With
// --project-report (a project only): project-report.pdf alone, the GUI's File -> Export project report (each
// blow's chosen solution, not matched again).
// All input is read, conditioned and matched before anything is written; a failed write removes what
// this run wrote, so an error never leaves a partial report.

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <QApplication>
#include <QString>

#include "../CliCommands.h"
#include "../CliFigures.h"
#include "project/ProjectFile.h"
#include "record/RecordReader.h"
#include "report/BlowReportData.h"
#include "report/ProjectReportData.h"
#include "statics/FieldLoadTestReader.h"
#include "widgets/FigureExporter.h"
#include "widgets/ReportDocument.h"
#include "widgets/StandardFigures.h"

namespace dm::cli {

namespace {

struct ReportOptions {
  std::vector<std::string> records;
  std::string out;
  std::string formats = "png,svg,pdf";
  std::string method = "auto";
  int elements = 10;
  std::string size = "1200x800";
  int dpi = 150;
  std::string units;
  std::string loadTest;
  std::string date;
  bool projectReport = false;
};

std::vector<std::string> splitFormats(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  std::string item;
  while (std::getline(s, item, ',')) {
    if (item.empty()) continue;
    if (item != "png" && item != "svg" && item != "pdf")
      throw InputError("--format: expected a list of png, svg, pdf, got '" + item + "'");
    out.push_back(item);
  }
  if (out.empty()) throw InputError("--format: no format given");
  return out;
}

std::string today() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[16];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", &tm);
  return buf;
}

//! The project report of every blow's chosen solution (the GUI's File -> Export project report).
void writeProjectReport(const Project& project, const std::optional<LoadTestCurve>& test, const std::string& date,
                        units::System system, const std::string& out) {
  const ProjectReportData data = prepareProjectReport(project, {}, test, date);
  if (data.blows.empty()) throw InputError("--project-report: no blow of the project has a solution");
  ensureFigureApplication();
  std::filesystem::create_directories(out);
  const std::string pdf = (std::filesystem::path(out) / "project-report.pdf").string();
  ReportDocument doc(data, system);
  const auto status = doc.renderProjectPdf(QString::fromStdString(pdf));
  if (status != ReportDocument::Status::Ok)
    throw InputError("cannot write " + pdf + ": " + ReportDocument::statusText(status).toStdString());
  std::cout << pdf << "\n";
  std::cout << "project report: " << data.blows.size() << " blows, " << data.unmatched.size() << " without a solution, "
            << doc.pageCount() << " pages\n";
}

}  // namespace

void registerReport(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand("report", "Standard figures and a PDF report of one or more blows");
  cmd->add_option("RECORD", o->records, "deltamatch-record CSV files (several: one project, in blow order)")
      ->required();
  cmd->add_option("--out", o->out, "output folder (created)")->required();
  cmd->add_option("--format", o->formats, "figure formats, comma-separated: png,svg,pdf (default all)");
  cmd->add_option("--method", o->method, "auto (default) or thesis")->check(CLI::IsMember({"auto", "thesis"}));
  cmd->add_option("--elements", o->elements, "number of soil elements N (default 10)")->check(CLI::Range(3, 200));
  cmd->add_option("--size", o->size, "figure size WxH in pixels (default 1200x800)");
  cmd->add_option("--dpi", o->dpi, "figure resolution (default 150)");
  cmd->add_option("--units", o->units, "si (default; a project: its units) or us")->check(CLI::IsMember({"si", "us"}));
  cmd->add_option("--load-test", o->loadTest, "field static load test for R_d (deltamatch-loadtest CSV)");
  cmd->add_option("--date", o->date, "date in the captions (default: today, UTC)");
  cmd->add_flag("--project-report", o->projectReport,
                "a project only: write project-report.pdf (title block, summary, every blow with its chosen "
                "solution) and nothing else");
  cmd->callback([o] {
    const std::vector<std::string> formats = splitFormats(o->formats);
    const FigureSize size = parseFigureSize(o->size, o->dpi);
    // A project brings its blows (with their markers), units and load test; options override them.
    const bool isProject = o->records.size() == 1 && std::filesystem::path(o->records[0]).extension() == ".dmproj";
    std::optional<Project> project;
    if (isProject) project = ProjectFile::read(o->records[0]);
    units::System system = project ? project->units : units::System::SI;
    if (!o->units.empty()) system = units::parseSystem(o->units);
    std::optional<LoadTestCurve> test;
    if (!o->loadTest.empty())
      test = FieldLoadTestReader().readFile(o->loadTest);
    else if (project && project->loadTestPath)
      test = FieldLoadTestReader().readFile(*project->loadTestPath);
    const std::string date = o->date.empty() ? today() : o->date;
    if (o->projectReport) {
      if (!project) throw InputError("--project-report: expects one project file (.dmproj)");
      writeProjectReport(*project, test, date, system, o->out);
      return;
    }
    MatchRequest request;
    request.method = parseMatchMethod(o->method);
    request.elements = o->elements;
    std::vector<BlowReportData> data;
    if (project) {
      data.reserve(project->blows.size());
      for (const ProjectBlow& b : project->blows) {
        const ConditioningParams cp = b.conditioning();
        const BlowSignals blow = condition(b.record, cp);
        data.push_back(
            completeBlowReport(b.record, b.recordPath, cp, blow, request, matchBlow(blow, request), test, date));
        data.back().site = project->site;  // the title block
        data.back().notes = b.notes;
      }
      if (data.empty()) throw InputError(o->records[0] + ": the project has no blows");
    } else {
      std::vector<Record> records;
      for (const std::string& p : o->records) records.push_back(RecordReader().readFile(p));
      data.reserve(records.size());
      for (std::size_t i = 0; i < records.size(); ++i)
        data.push_back(prepareBlowReport(records[i], o->records[i], request, test, date));
    }

    ensureFigureApplication();
    std::vector<const BlowReportData*> all;
    for (const auto& d : data) all.push_back(&d);
    namespace fs = std::filesystem;
    fs::create_directories(o->out);
    std::vector<std::string> written;
    auto fail = [&](const std::string& what) {
      for (const auto& w : written) fs::remove(w);
      throw InputError(what);
    };
    auto write = [&](PlotView* plot, const std::string& stem) {
      for (const std::string& ext : formats) {
        const std::string path = (fs::path(o->out) / (stem + "." + ext)).string();
        const auto status = FigureExporter::renderTo(plot, QString::fromStdString(path),
                                                     QSize(size.width_px, size.height_px), size.dpi);
        if (status != FigureExporter::Status::Ok)
          fail("cannot write " + path + ": " + FigureExporter::statusText(status).toStdString());
        written.push_back(path);
      }
    };
    const bool several = data.size() > 1;
    for (const StandardFigureInfo& info : standardFigures()) {
      const bool projectFigure = info.id == StandardFigure::CapacityByBlow || info.id == StandardFigure::Regression;
      if (projectFigure) {
        QString why;
        auto fig = makeStandardFigure(info.id, all, system, &why);
        if (!fig) {
          std::cerr << "skipped " << info.key << ": " << why.toStdString() << "\n";
          continue;
        }
        write(fig.get(), info.key);
        continue;
      }
      for (std::size_t i = 0; i < data.size(); ++i) {
        auto fig = makeStandardFigure(info.id, {&data[i]}, system);
        // Several blows: "NN_<record>_" keeps the files apart even when two blows share a record.
        char number[24];
        std::snprintf(number, sizeof number, "%02zu_", i + 1);
        const std::string prefix =
            several ? number + fs::path(data[i].recordPath).stem().string() + "_" : std::string();
        write(fig.get(), prefix + info.key);
      }
    }
    ReportDocument doc(all, system);
    const std::string pdf = (fs::path(o->out) / "report.pdf").string();
    const auto status = doc.renderPdf(QString::fromStdString(pdf));
    if (status != ReportDocument::Status::Ok)
      fail("cannot write " + pdf + ": " + ReportDocument::statusText(status).toStdString());
    written.push_back(pdf);
    for (const auto& w : written) std::cout << w << "\n";
    std::cout << "report: " << doc.pageCount() << " pages, " << written.size() << " files\n";
  });
}

}  // namespace dm::cli
