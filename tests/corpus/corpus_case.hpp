#pragma once
// The malformed-input corpus (tests/corpus): its case tables and one case run in a child
// process, so that a crash or a hang is recorded as such instead of ending the test.

#include <string>
#include <vector>

namespace pedi::test {

struct CorpusCase {
  std::string file;     ///< path of the input
  std::string loader;   ///< "urdf", "urdf_trb", "nmpc" or "wbc"
  std::string outcome;  ///< "ok", "error" or "open" (a known defect, recorded only)
  std::string part;     ///< what an error message must contain
};

/// The rows of every *.tsv in `folder` ('#' lines are comments), in file then row order.
std::vector<CorpusCase> readCorpus(const std::string& folder);

/// How one run ended, compared with what the case expects.
enum class CorpusResult {
  kAccepted,        ///< loaded, as expected
  kRejected,        ///< std::invalid_argument containing the expected part
  kWrongMessage,    ///< std::invalid_argument without the expected part
  kFalseReject,     ///< refused a valid input
  kSilentAccept,    ///< loaded an input that must be refused
  kOtherException,  ///< an exception type the loaders do not document
  kCrash,           ///< died on a signal or ran past the time limit
};
const char* name(CorpusResult r);

struct CorpusRun {
  CorpusResult result;
  std::string detail;  ///< the message, exception type or signal
};

/// Loads c.file with c.loader in a forked child (time limit `timeout_s`).
CorpusRun runCorpusCase(const CorpusCase& c, int timeout_s = 30);

}  // namespace pedi::test
