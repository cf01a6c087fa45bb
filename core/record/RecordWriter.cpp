#include "record/RecordWriter.h"

#include "common/AtomicFile.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

namespace dm {

namespace {

std::string number(double v) {
  char buf[40];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 17);
  return std::string(buf, res.ptr);
}

void checkMetadataText(const std::string& text, const std::string& what, bool isKey) {
  if (text.find_first_of("\r\n") != std::string::npos)
    throw std::invalid_argument("record " + what + " contains a line break: '" + text + "'");
  if (isKey && (text.empty() || text.find(':') != std::string::npos))
    throw std::invalid_argument("record metadata key must be non-empty and without ':': '" + text + "'");
}

}  // namespace

void RecordWriter::write(const Record& record, std::ostream& out) const {
  record.validate();
  const bool us = m_system == units::System::US;
  checkMetadataText(record.name, "name", false);
  checkMetadataText(record.blow, "blow", false);

  out << "# deltamatch-record 1\n";
  if (!record.name.empty()) out << "# name: " << record.name << "\n";
  if (!record.blow.empty()) out << "# blow: " << record.blow << "\n";
  const auto& segs = record.pile.segments();
  if (segs.size() == 1) {
    const PileSegment& s = segs.front();
    if (us) {
      out << "# pile.length_ft: " << number(s.length_m / units::ft) << "\n"
          << "# pile.area_in2: " << number(s.area_m2 / units::in2) << "\n"
          << "# pile.modulus_psi: " << number(s.modulus_Pa / units::psi) << "\n"
          << "# pile.unit_weight_pcf: " << number(s.density_kgpm3 / units::pcf) << "\n";
    } else {
      out << "# pile.length_m: " << number(s.length_m) << "\n"
          << "# pile.area_m2: " << number(s.area_m2) << "\n"
          << "# pile.modulus_Pa: " << number(s.modulus_Pa) << "\n"
          << "# pile.density_kgpm3: " << number(s.density_kgpm3) << "\n";
    }
  } else {
    // The segment list is SI in both systems (see RecordReader.h).
    out << "# pile.segments: ";
    for (size_t k = 0; k < segs.size(); ++k) {
      const PileSegment& s = segs[k];
      out << (k ? "; " : "") << number(s.length_m) << "," << number(s.area_m2) << "," << number(s.modulus_Pa) << ","
          << number(s.density_kgpm3);
    }
    out << "\n";
  }
  for (const auto& [key, value] : record.extraMetadata) {
    checkMetadataText(key, "metadata key", true);
    checkMetadataText(value, "metadata value", false);
    out << "# " << key << ": " << value << "\n";
  }

  const bool accel = record.motionKind == MotionKind::Acceleration;
  const double tf = us ? units::ms : 1.0;
  const double ff = us ? units::kip : units::kN;
  const double mf = accel ? (us ? units::g : 1.0) : (us ? units::ft : 1.0);
  const std::string motionName = accel ? "accel" : "velocity";
  const std::string motionUnit = accel ? (us ? "g" : "mps2") : (us ? "ftps" : "mps");

  out << (us ? "t_ms" : "t_s");
  for (size_t k = 0; k < record.force_N.size(); ++k) out << ",force" << k + 1 << (us ? "_kip" : "_kN");
  for (size_t k = 0; k < record.motion.size(); ++k) out << "," << motionName << k + 1 << "_" << motionUnit;
  out << "\n";
  for (int i = 0; i < record.sampleCount(); ++i) {
    out << number(record.time_s(i) / tf);
    for (const auto& f : record.force_N) out << "," << number(f(i) / ff);
    for (const auto& m : record.motion) out << "," << number(m(i) / mf);
    out << "\n";
  }
  if (!out) throw std::runtime_error("writing the record failed");
}

void RecordWriter::writeFile(const Record& record, const std::string& path) const {
  writeFileAtomically(path, [&](std::ostream& out) { write(record, out); });
}

}  // namespace dm
