// Corpus tables and the forked run of one case.
#include "corpus/corpus_case.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <typeinfo>

#include "pedi/nmpc/nmpc_config.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/wbc/wbc_config.hpp"

namespace pedi::test {

std::vector<CorpusCase> readCorpus(const std::string& folder) {
  std::vector<std::string> tables;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (e.path().extension() == ".tsv") tables.push_back(e.path().string());
  std::sort(tables.begin(), tables.end());
  std::vector<CorpusCase> cases;
  for (const auto& t : tables) {
    std::ifstream in(t);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::vector<std::string> cols;
      std::stringstream ss(line);
      std::string col;
      while (std::getline(ss, col, '\t')) cols.push_back(col);
      if (cols.size() < 3)
        throw std::runtime_error("corpus table " + t + ": bad row '" + line + "'");
      cols.resize(4);
      cases.push_back({folder + "/" + cols[0], cols[1], cols[2], cols[3]});
    }
  }
  return cases;
}

const char* name(CorpusResult r) {
  switch (r) {
    case CorpusResult::kAccepted:
      return "accepted";
    case CorpusResult::kRejected:
      return "rejected";
    case CorpusResult::kWrongMessage:
      return "wrong message";
    case CorpusResult::kFalseReject:
      return "false reject";
    case CorpusResult::kSilentAccept:
      return "silent accept";
    case CorpusResult::kOtherException:
      return "other exception";
    case CorpusResult::kCrash:
      return "crash";
  }
  return "?";
}

namespace {

void load(const CorpusCase& c) {
  if (c.loader == "urdf") {
    (void)rbd::RobotModel::fromUrdfFile(c.file);
  } else if (c.loader == "urdf_trb") {
    (void)rbd::trbParamsFromUrdf(rbd::RobotModel::fromUrdfFile(c.file));
  } else if (c.loader == "nmpc") {
    (void)NmpcConfig::fromYamlFile(c.file);
  } else if (c.loader == "wbc") {
    (void)WbcConfig::fromYamlFile(c.file);
  } else {
    throw std::logic_error("unknown corpus loader '" + c.loader + "'");
  }
}

// What the child reports: a kind letter, then the text.
std::string runInChild(const CorpusCase& c) {
  try {
    load(c);
    return "A";
  } catch (const std::invalid_argument& e) {
    return std::string("I") + e.what();
  } catch (const std::exception& e) {
    return std::string("O") + typeid(e).name() + ": " + e.what();
  } catch (...) {
    return "Ounknown exception";
  }
}

}  // namespace

CorpusRun runCorpusCase(const CorpusCase& c, int timeout_s) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    close(fds[0]);
    alarm(static_cast<unsigned>(timeout_s));
    const std::string report = runInChild(c);
    std::size_t off = 0;
    while (off < report.size()) {
      const ssize_t n = write(fds[1], report.data() + off, report.size() - off);
      if (n <= 0) break;
      off += static_cast<std::size_t>(n);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string report;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof(buf))) > 0;) report.append(buf, buf + n);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || report.empty()) {
    const std::string why = WIFSIGNALED(status)
                                ? std::string("signal ") + strsignal(WTERMSIG(status))
                                : "exit status " + std::to_string(WEXITSTATUS(status));
    return {CorpusResult::kCrash, why};
  }
  const char kind = report[0];
  const std::string text = report.substr(1);
  const bool valid = c.outcome == "ok";
  if (kind == 'A') return {valid ? CorpusResult::kAccepted : CorpusResult::kSilentAccept, ""};
  if (kind == 'O') return {CorpusResult::kOtherException, text};
  if (valid) return {CorpusResult::kFalseReject, text};
  return {text.find(c.part) != std::string::npos ? CorpusResult::kRejected
                                                 : CorpusResult::kWrongMessage,
          text};
}

}  // namespace pedi::test
