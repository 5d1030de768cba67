#pragma once
// Shared by the examples: draws a CSV log with examples/plot_csv.py (one subplot per column
// against the first) when /usr/bin/python3 has matplotlib; the examples work without it.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace pedi::examples {

/// Writes `png` from `csv` (columns: comma-separated names). Returns false, after saying so, when
/// Python or matplotlib is missing.
inline bool plotCsv(const std::string& csv, const std::string& png, const std::string& columns) {
  const std::string script = std::string(PEDI_SOURCE_DIR) + "/examples/plot_csv.py";
  const std::string cmd =
      "/usr/bin/python3 " + script + " " + csv + " " + png + " " + columns + " 2>/dev/null";
  if (std::system(cmd.c_str()) == 0) {
    std::printf("plot: %s\n", png.c_str());
    return true;
  }
  std::printf("plot skipped (needs /usr/bin/python3 with python3-matplotlib)\n");
  return false;
}

}  // namespace pedi::examples
