#pragma once
//! \file StandardFigures.h
//! The standard report figures, each a function of one blow's report data (or of several blows):
//! built as PlotViews (the GUI's plot wrapper) so the GUI, the CLI and the PDF report draw the same
//! thing, rendered off-screen with FigureExporter.

#include <memory>
#include <vector>

#include <QString>

#include "report/BlowReportData.h"
#include "units/Units.h"
#include "widgets/PlotView.h"

namespace dm {

//! The figures of a report.
enum class StandardFigure {
  Record,          //!< F and Z v with impact, S_p, t_m and 2L/c (Fig. 2.1)
  Waves,           //!< waves down and up at the gauges, WD = (F + Z v)/2, WU = (F - Z v)/2, and computed WU
  ForceMatch,      //!< measured and computed top force with Z v (Figs. 3.2 ff.)
  DeltaCurves,     //!< Measured and Reduced Delta curves with the t_i guides (Fig. A3.7, A3.65)
  ErrorDelta,      //!< Error Delta curves by iteration cycle with the CR1-CR3 bands (Fig. A3.8, A3.74)
  StaticResults,   //!< predicted and measured load-penetration with R_d (Fig. 3.3, Ch. III.1)
  PileForces,      //!< forces in the pile from shear and from damping, and the dynamic extremes (Fig. 3.3)
  Displacements,   //!< top, middle and toe displacement (Fig. 3.4)
  Resistance,      //!< S0, max damping force and quake along the pile
  CapacityByBlow,  //!< R_o with its range per blow
  Regression,      //!< predicted R_o against R_d with the fit and +-sigma lines (Figs. 3.50-3.52)
  Extrema          //!< max compression and tension stress along the pile over the blow (PileExtrema, Ch. III.4)
};

//! Name (file stem) and title of a figure.
struct StandardFigureInfo {
  StandardFigure id;
  const char* key;    //!< e.g. "force_match"
  const char* title;  //!< e.g. "Measured and computed top force"
};

//! All standard figures in report order.
const std::vector<StandardFigureInfo>& standardFigures();
//! Info of one figure.
const StandardFigureInfo& standardFigureInfo(StandardFigure id);

//! Builds figure \p id for \p blows (the single-blow figures use the first one) in \p system units, with
//! the caption block (pile, blow, method, date) as footer. Returns nullptr and sets \p why when the
//! figure does not apply (Regression needs at least three blows with R_d; Extrema a final analysis with
//! histories). Throws std::invalid_argument
//! when \p blows is empty.
std::unique_ptr<PlotView> makeStandardFigure(StandardFigure id, const std::vector<const BlowReportData*>& blows,
                                             units::System system, QString* why = nullptr);

}  // namespace dm
