#include <cstdio>

#include "CliCommands.h"
#include "CliFigures.h"

namespace dm::cli {

FigureSize parseFigureSize(const std::string& text, int dpi) {
  FigureSize s;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &s.width_px, &s.height_px, &tail) != 2 || s.width_px < 16 ||
      s.height_px < 16 || s.width_px > 20000 || s.height_px > 20000)
    throw InputError("--size: expected WxH in pixels, 16..20000 each (e.g. 1200x800), got '" + text + "'");
  if (dpi < 10 || dpi > 2400) throw InputError("--dpi: expected 10..2400, got " + std::to_string(dpi));
  s.dpi = dpi;
  return s;
}

}  // namespace dm::cli
