// deltamatch-cli stats TABLE.csv --x COLUMN --y COLUMN [--exclude ROWS] [--sigma n-2|n] [--json OUT]
//                     [--figure FILE.png|svg|pdf [--size WxH] [--dpi N] [--units si|us]]
// Least-squares line y = m x + b (thesis (3.5), (3.6)) over the rows of a CSV table such as
// data/thesis/table_3_4.csv. Rows whose first-column value is listed in --exclude are left out;
// rows with an empty x or y cell are skipped and counted. --sigma n uses the residual variance SSE/n
// for sigma_m and sigma_b, which is what reproduces the thesis's Table 3.6 (Phase IIA, Phase III).
// --figure draws the points, the fit and the +-sigma lines as in Figs. 3.50-3.52; the columns must be
// forces with the unit in the name (_N, _kN or _kip).

#include <cstdio>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "CliCommands.h"
#include "CliFigures.h"
#include "record/RecordError.h"
#include "stats/CsvTable.h"
#include "stats/LinearRegression.h"
#include "units/Units.h"

namespace dm::cli {

namespace {

std::set<std::string> parseExclude(const std::string& list) {
  std::set<std::string> out;
  std::stringstream s(list);
  std::string item;
  while (std::getline(s, item, ',')) {
    const auto first = item.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    const auto last = item.find_last_not_of(" \t");
    out.insert(item.substr(first, last - first + 1));
  }
  return out;
}

int requireColumn(const CsvTable& t, const std::string& name, const char* option) {
  const auto idx = t.columnIndex(name);
  if (!idx) {
    std::string have;
    for (const auto& c : t.columns()) have += (have.empty() ? "" : ", ") + c;
    throw RecordError(t.sourceName(), t.headerLine(),
                      std::string(option) + ": no column '" + name + "' (columns: " + have + ")");
  }
  return *idx;
}

//! SI factor of a force column from its name's unit suffix; throws InputError for other columns.
double forceFactor(const std::string& column) {
  auto endsWith = [&](const std::string& suffix) {
    return column.size() > suffix.size() && column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith("_kip")) return units::kip;
  if (endsWith("_kN")) return units::kN;
  if (endsWith("_N")) return 1.0;
  throw InputError("--figure: column '" + column + "' is not a force with its unit in the name (_N, _kN or _kip)");
}

}  // namespace

void registerStats(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("stats", "Least-squares line y = m x + b with sigma_m, sigma_b and r (thesis 3.5, 3.6)");
  auto table = std::make_shared<std::string>();
  auto xName = std::make_shared<std::string>();
  auto yName = std::make_shared<std::string>();
  auto exclude = std::make_shared<std::string>();
  auto json = std::make_shared<std::string>();
  auto sigma = std::make_shared<std::string>("n-2");
  cmd->add_option("TABLE", *table, "CSV table with a header row ('#' lines are comments)")->required();
  cmd->add_option("--x", *xName, "column of the regressor x (e.g. the prediction R_o)")->required();
  cmd->add_option("--y", *yName, "column of y (e.g. the measured R_d)")->required();
  cmd->add_option("--exclude", *exclude, "comma-separated values of the first column whose rows are left out");
  cmd->add_option("--sigma", *sigma, "residual variance for sigma_m, sigma_b: SSE/(n-2) (default) or SSE/n (thesis)")
      ->check(CLI::IsMember({"n-2", "n"}));
  cmd->add_option("--json", *json, "write n, m, b, sigma_m, sigma_b, r, skipped as JSON");
  auto figure = std::make_shared<std::string>();
  auto size = std::make_shared<std::string>("900x700");
  auto dpi = std::make_shared<int>(96);
  auto unitsText = std::make_shared<std::string>();
  cmd->add_option("--figure", *figure, "draw the points, fit and +-sigma lines (Figs. 3.50-3.52): .png, .svg or .pdf");
  cmd->add_option("--size", *size, "figure size WxH in pixels (default 900x700)");
  cmd->add_option("--dpi", *dpi, "figure resolution (default 96)");
  cmd->add_option("--units", *unitsText, "figure units si (kN) or us (kip); default: those of the x column")
      ->check(CLI::IsMember({"si", "us"}));
  cmd->callback([=] {
    const CsvTable t = CsvTable::readFile(*table);
    const int xc = requireColumn(t, *xName, "--x");
    const int yc = requireColumn(t, *yName, "--y");
    const std::set<std::string> excluded = parseExclude(*exclude);
    std::vector<double> xs, ys;
    int skipped = 0, excludedRows = 0;
    for (int row = 0; row < t.rowCount(); ++row) {
      if (excluded.count(t.cell(row, 0)) != 0) {
        ++excludedRows;
        continue;
      }
      const auto x = t.number(row, xc);
      const auto y = t.number(row, yc);
      if (!x || !y) {
        ++skipped;
        continue;
      }
      xs.push_back(*x);
      ys.push_back(*y);
    }
    // A typo in --exclude would silently change the fit: every listed value must name a row.
    for (const auto& e : excluded) {
      bool found = false;
      for (int row = 0; row < t.rowCount() && !found; ++row) found = t.cell(row, 0) == e;
      if (!found) throw InputError("--exclude: " + *table + " has no row with " + t.columns()[0] + " = '" + e + "'");
    }
    if (xs.size() < 3)
      throw InputError(*table + ": only " + std::to_string(xs.size()) + " rows with both '" + *xName + "' and '" +
                       *yName + "' (need at least 3)");
    const LinearRegression fit(
        Eigen::Map<const Eigen::VectorXd>(xs.data(), static_cast<Eigen::Index>(xs.size())),
        Eigen::Map<const Eigen::VectorXd>(ys.data(), static_cast<Eigen::Index>(ys.size())),
        *sigma == "n" ? LinearRegression::Denominator::N : LinearRegression::Denominator::NMinus2);
    std::printf("%s: %s = m * %s + b over %d rows (%d excluded, %d skipped for an empty cell)\n", table->c_str(),
                yName->c_str(), xName->c_str(), fit.n(), excludedRows, skipped);
    std::printf("  m = %.4f +- %.4f, b = %.3f +- %.3f, r = %.4f (sigmas from %s)\n", fit.slope(), fit.sigmaSlope(),
                fit.intercept(), fit.sigmaIntercept(), fit.r(), *sigma == "n" ? "SSE/n" : "SSE/(n-2)");
    if (!figure->empty()) {
      const double fx = forceFactor(*xName), fy = forceFactor(*yName);
      const units::System system = unitsText->empty() ? (fx == units::kip ? units::System::US : units::System::SI)
                                                      : units::parseSystem(*unitsText);
      Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(xs.data(), static_cast<Eigen::Index>(xs.size())) * fx;
      Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(ys.data(), static_cast<Eigen::Index>(ys.size())) * fy;
      auto bare = [](const std::string& column) {
        return column.substr(0, column.rfind('_'));
      };  // unit goes on the axis
      writeCorrelationFigure(*figure, x, y, bare(*xName), bare(*yName), system, *sigma == "n",
                             parseFigureSize(*size, *dpi));
      std::cout << "wrote " << *figure << "\n";
    }
    if (!json->empty()) {
      nlohmann::json j;
      j["n"] = fit.n();
      j["m"] = fit.slope();
      j["b"] = fit.intercept();
      j["sigma_m"] = fit.sigmaSlope();
      j["sigma_b"] = fit.sigmaIntercept();
      j["r"] = fit.r();  // NaN (all y equal) is written as null
      j["skipped"] = skipped;
      writeFileAtomically(*json, j.dump(2) + "\n");
      std::cout << "wrote " << *json << "\n";
    }
  });
}

}  // namespace dm::cli
