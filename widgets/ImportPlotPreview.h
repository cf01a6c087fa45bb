#pragma once
//! \file ImportPlotPreview.h
//! The import wizard's plot preview: the mapped force and motion columns of the previewed file, in SI.

#include <vector>

#include <QString>
#include <QWidget>

#include "record/CsvImport.h"

class QLabel;

namespace dm {

class PlotView;

//! Two small plots side by side: the force channels (kN) and the acceleration (m/s²) or velocity (m/s)
//! channels, over time (ms) or, without a time column and sampling rate, over the sample number. Values are
//! read with dm::readMappedColumns, so the scale factor and unit conversion are those of the import. A file
//! or mapping that cannot be read is named in a line below the plots instead of curves.
class ImportPlotPreview : public QWidget {
  Q_OBJECT

 public:
  static constexpr long kPreviewRows = 20000;  //!< data rows read (a record is a few thousand samples)

  //! One mapped column: its role code ("time", "F1", "A2", ...) and mapping.
  struct Channel {
    QString code;
    ColumnMapping mapping;
  };

  explicit ImportPlotPreview(QWidget* parent = nullptr);

  //! Reads \p file with the layout of \p layout (delimiter, decimal, skipped lines, header) and plots
  //! \p channels; \p samplingRate_Hz gives the time axis when no channel is the time (0: sample number).
  void showChannels(const QString& file, const CsvImportSpec& layout, const std::vector<Channel>& channels,
                    double samplingRate_Hz);
  //! Removes all curves (no file).
  void clear();

  //! The force plot (curves "F1".."F4", kN).
  [[nodiscard]] PlotView* forcePlot() const { return m_force; }
  //! The motion plot (curves "A1".."A4" in m/s² or "V1".."V4" in m/s).
  [[nodiscard]] PlotView* motionPlot() const { return m_motion; }
  //! The message below the plots: empty, or why nothing is plotted.
  [[nodiscard]] QString message() const;

 private:
  PlotView* m_force;
  PlotView* m_motion;
  QLabel* m_message;
};

}  // namespace dm
