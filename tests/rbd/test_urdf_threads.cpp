// The URDF loader from several threads at once: every refusal carries its own thread's urdfdom
// message (none lost, none mixed), valid loads stay correct, and console_bridge's output
// handler is the one installed before, so a later urdfdom or console_bridge log is safe. Built
// into the normal suite and, in the clang build, with AddressSanitizer and ThreadSanitizer on
// the loader's own sources (tests/rbd/CMakeLists.txt).
#include <console_bridge/console.h>
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "pedi/rbd/robot_model.hpp"

namespace pedi::rbd {
namespace {

constexpr int kIterations = 300;

// Passes the loader's own checks; urdfdom refuses it (a revolute joint without <limit>) and says
// so through console_bridge, naming the joint.
std::string refusedByUrdfdom(const std::string& joint) {
  return "<robot name=\"r\"><link name=\"base\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" "
         "ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>"
         "<link name=\"arm\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" "
         "ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link><joint name=\"" +
         joint +
         "\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>"
         "<axis xyz=\"0 0 1\"/></joint></robot>";
}

std::string valid() {
  std::string xml = refusedByUrdfdom("shoulder");
  xml.replace(xml.find("</joint>"), 0,
              "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>");
  return xml;
}

// Counts what reaches the handler that the application installed.
class CountingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel, const char*, int) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    messages.push_back(text);
  }
  std::vector<std::string> take() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return std::move(messages);
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> messages;
};

struct Tally {
  int loaded = 0, refused_own = 0, refused_other = 0, unexpected = 0;
};

// `tag` empty: loads the valid model; otherwise loads documents refused for joint "<tag>_<i>".
Tally run(const std::string& tag) {
  Tally t;
  const std::string ok = valid();
  for (int i = 0; i < kIterations; ++i) {
    const std::string joint = tag + "_" + std::to_string(i);
    try {
      const RobotModel m = RobotModel::fromUrdfString(tag.empty() ? ok : refusedByUrdfdom(joint));
      t.loaded += tag.empty() && m.nv() == 7 ? 1 : 0;
      t.unexpected += tag.empty() ? 0 : 1;
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      if (tag.empty()) {
        ++t.unexpected;
      } else if (msg.find("Joint [" + joint + "]") != std::string::npos &&
                 msg.find("Joint [", msg.find("Joint [") + 1) == std::string::npos) {
        ++t.refused_own;  // its own message, and only one
      } else {
        ++t.refused_other;
      }
    }
  }
  return t;
}

void runPair(const std::string& tag_a, const std::string& tag_b) {
  CountingHandler app;
  console_bridge::useOutputHandler(&app);
  Tally a, b;
  std::thread ta([&] { a = run(tag_a); });
  std::thread tb([&] { b = run(tag_b); });
  ta.join();
  tb.join();
  for (const Tally* t : {&a, &b}) {
    EXPECT_EQ(t->unexpected, 0);
    EXPECT_EQ(t->refused_other, 0);
  }
  EXPECT_EQ(a.loaded + a.refused_own, kIterations);
  EXPECT_EQ(b.loaded + b.refused_own, kIterations);
  // The loader's messages went to the loader, not to the application's handler ...
  EXPECT_TRUE(app.take().empty());
  // ... which is installed again, and gets what others log.
  EXPECT_EQ(console_bridge::getOutputHandler(), &app);
  CONSOLE_BRIDGE_logError("after the loads");
  const std::vector<std::string> after = app.take();
  ASSERT_EQ(after.size(), 1u);
  EXPECT_NE(after[0].find("after the loads"), std::string::npos);
  console_bridge::restorePreviousOutputHandler();
}

TEST(UrdfThreads, TwoThreadsOfRefusedDocuments) { runPair("a", "b"); }

TEST(UrdfThreads, ValidAndRefusedDocuments) { runPair("", "b"); }

TEST(UrdfThreads, TwoThreadsOfValidDocuments) { runPair("", ""); }

TEST(UrdfThreads, ApplicationLogsWhileAnotherThreadParses) {
  CountingHandler app;
  console_bridge::useOutputHandler(&app);
  std::atomic<bool> done{false};
  Tally loads;
  std::thread parser([&] {
    loads = run("p");
    done = true;
  });
  int logged = 0;
  while (!done) {
    CONSOLE_BRIDGE_logError("application message");
    ++logged;
  }
  parser.join();
  EXPECT_EQ(loads.refused_own, kIterations);
  // Every application message reached the application's handler, none the parser's errors.
  const std::vector<std::string> got = app.take();
  EXPECT_EQ(static_cast<int>(got.size()), logged);
  for (const auto& m : got) EXPECT_EQ(m.find("Joint ["), std::string::npos) << m;
  EXPECT_EQ(console_bridge::getOutputHandler(), &app);
  console_bridge::restorePreviousOutputHandler();
}

}  // namespace
}  // namespace pedi::rbd
