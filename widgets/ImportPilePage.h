#pragma once
//! \file ImportPilePage.h
//! Import wizard page 3: the pile below the gauges (uniform or a list of segments), name and blow id.

#include <array>
#include <vector>

#include <QString>

#include "record/CsvImport.h"
#include "units/Units.h"
#include "widgets/ImportPage.h"

class QComboBox;
class QLineEdit;
class QTableWidget;

namespace dm {

//! The pile of the mapping as a table of uniform segments, top first (one row = a uniform pile): length
//! below the gauges, area, Young's modulus and either the density ρ or the wave speed c, in SI (m, m², GPa,
//! kg/m³, m/s) or US customary (ft, in², ksi, lb/ft³, ft/s) display units. Switching the unit system
//! converts the entries. The record name and blow id are entered here too.
class ImportPilePage : public ImportPage {
  Q_OBJECT

 public:
  //! What the fourth column holds.
  enum class WaveInput { Density, WaveSpeed };

  explicit ImportPilePage(QWidget* parent = nullptr);

  //! Switches the display units (converts the entered values).
  void setUnitSystem(units::System system);
  //! The display unit system.
  [[nodiscard]] units::System unitSystem() const { return m_system; }
  //! Switches the fourth column between ρ and c (converts the entered values when E is known).
  void setWaveInput(WaveInput input);
  //! What the fourth column holds.
  [[nodiscard]] WaveInput waveInput() const { return m_wave; }

  //! Number of segments (rows); at least 1.
  void setSegmentCount(int count);
  //! Number of segments.
  [[nodiscard]] int segmentCount() const;
  //! Sets segment \p row in display units: length, area, modulus and ρ or c (see waveInput()).
  void setSegment(int row, double length, double area, double modulus, double densityOrWaveSpeed);
  //! Record name and blow id of the mapping.
  void setNameAndBlow(const QString& name, const QString& blow);

  //! Writes the pile, name and blow into \p spec. False with \p error set if an entry is not a positive number.
  bool applyTo(CsvImportSpec& spec, QString* error) const;
  //! Shows the pile, name and blow of \p spec in the current units.
  void load(const CsvImportSpec& spec);

 private:
  //! Entries of every row in SI (4th: ρ or c per m_wave); false with \p error on a bad entry.
  bool readSi(std::vector<std::array<double, 4>>& rows, QString* error) const;
  void showSi(const std::vector<std::array<double, 4>>& rows);
  void relabel();

  units::System m_system = units::System::SI;
  WaveInput m_wave = WaveInput::Density;
  QComboBox* m_units;
  QComboBox* m_waveBox;
  QLineEdit* m_name;
  QLineEdit* m_blow;
  QTableWidget* m_table;
};

}  // namespace dm
