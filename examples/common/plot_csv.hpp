#pragma once
// Shared by the examples: runs a plotting script with Debian's /usr/bin/python3 (the interpreter
// that has python3-matplotlib) when it has matplotlib; the examples work without it.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace pedi::examples {

/// Runs `/usr/bin/python3 script args`. Returns false, after saying so, when Python or
/// matplotlib is missing or the script fails.
inline bool runPlotScript(const std::string& script, const std::string& args) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    std::printf("plot skipped (needs /usr/bin/python3 with python3-matplotlib)\n");
    return false;
  }
  const std::string cmd = "/usr/bin/python3 \"" + script + "\" " + args;
  return std::system(cmd.c_str()) == 0;
}

/// Writes `png` from `csv` with examples/plot_csv.py: one subplot per column (comma-separated
/// names) against the first.
inline bool plotCsv(const std::string& csv, const std::string& png, const std::string& columns) {
  const bool ok = runPlotScript(std::string(PEDI_SOURCE_DIR) + "/examples/plot_csv.py",
                                "\"" + csv + "\" \"" + png + "\" " + columns);
  if (ok) std::printf("plot: %s\n", png.c_str());
  return ok;
}

}  // namespace pedi::examples
