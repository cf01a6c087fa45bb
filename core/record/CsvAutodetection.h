#pragma once
//! \file CsvAutodetection.h
//! Guesses the layout and the column mapping of a generic CSV/ASCII file from its first lines, so that the
//! import wizard and `deltamatch-cli import` start from a filled-in mapping instead of "ignore" everywhere.

#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "record/CsvImport.h"

namespace dm {

//! What one header cell says about its column.
struct ColumnGuess {
  ColumnRole role = ColumnRole::Ignore;
  int channel = 0;   //!< the channel number written in the header (F2 -> 2); 0 when it gives none
  std::string unit;  //!< CsvImport unit string ("kN", "g", "mps2", ...); empty when the header names none
  std::string why;   //!< why the column stays ignored (empty when the name is recognized)
};

//! Reads one header cell: a name (t, time; F, force; A, acc, accel, acceleration; V, vel, velocity), an optional
//! channel number 1..4 and an optional unit in brackets, after an underscore or after a blank: 't [ms]',
//! 'time (s)', 'F1 [kN]', 'Force2 (kip)', 'A1 [g]', 'acc1 m/s2', 'V1 [ft/s]', 'v2 [m/s]', 'force1_kN'.
//! Unknown names, a channel beyond 4, a numbered time, or a unit of another kind ('V [V]', 'A1 [mA]') stay
//! Ignore with the reason in \p why.
ColumnGuess guessColumn(std::string_view header);

//! The layout and mapping guessed for a file.
struct CsvAutodetection {
  //! Delimiter, decimal separator, skipped lines, header flag and the recognized columns (time first, then
  //! force, acceleration and velocity channels in channel order). Pile, name, blow and sampling rate are left
  //! empty: the file does not tell them.
  CsvImportSpec spec;
  std::vector<std::string> header;  //!< the header row's cells (empty without a header row)
  std::vector<std::string> notes;   //!< what was assumed or left out, one sentence each, for the user
};

//! Lines read to guess the layout; metadata blocks longer than this are not recognized.
inline constexpr int kAutodetectLines = 200;

//! Guesses the layout of \p path: the delimiter (tab, ';', ',', blanks) and decimal separator for which the
//! most lines split into the same number (>= 2) of numbers, the header as the line before those rows when it
//! has as many cells, comment and metadata lines above it skipped; then guessColumn() for each header cell.
//! A channel number given twice keeps its first column; unnumbered channels take the free numbers in column
//! order; with both acceleration and velocity columns the accelerations are kept (CsvImport maps one motion
//! kind). A time column without a unit is taken as s when its step is below 1e-3, else ms. Throws
//! dm::RecordError for a file that cannot be read, is not text, or has no rows of numbers in its first lines.
CsvAutodetection autodetectCsv(const std::string& path);
//! As above, from a stream (no binary check); errors name \p sourceName.
CsvAutodetection autodetectCsv(std::istream& in, const std::string& sourceName);

}  // namespace dm
