// The URDF loader against hostile input: unreadable numbers that urdfdom would read as 0,
// out-of-range values, documents that are huge, deep or not files, DOCTYPE, a base fixed to
// the world. Each is refused with std::invalid_argument naming what is wrong.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pedi/rbd/robot_model.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/rbd/urdf_limits.hpp"
#include "rbd/rbd_test_util.hpp"

namespace pedi::rbd {
namespace {

std::string tron1Text() {
  std::ifstream f(test::tron1UrdfPath());
  return std::string(std::istreambuf_iterator<char>(f), {});
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string refusal(const std::string& xml) {
  try {
    (void)RobotModel::fromUrdfString(xml);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<loaded>";
}

void expectRefused(const std::string& xml, const std::vector<std::string>& parts) {
  const std::string msg = refusal(xml);
  for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << msg << "\nlacks: " << p;
}

// A chain of n links joined by continuous joints.
std::string chain(int n) {
  std::string xml = "<robot name=\"chain\">";
  for (int k = 0; k < n; ++k)
    xml += "<link name=\"l" + std::to_string(k) +
           "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" "
           "iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>";
  for (int k = 1; k < n; ++k)
    xml += "<joint name=\"j" + std::to_string(k) + "\" type=\"continuous\"><parent link=\"l" +
           std::to_string(k - 1) + "\"/><child link=\"l" + std::to_string(k) +
           "\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 0 1\"/></joint>";
  return xml + "</robot>";
}

TEST(UrdfHostileInput, UnreadableTorsoMassIsNamedNotZeroed) {
  const std::string tron1 = tron1Text();
  for (const char* bad : {"9,585", "abc", "nan"}) {
    const std::string xml =
        replaced(tron1, "<mass value=\"9.585\"/>", std::string("<mass value=\"") + bad + "\"/>");
    expectRefused(xml, {"link 'base_Link'", "<inertial><mass>", "'value'", bad});
  }
}

TEST(UrdfHostileInput, TrbParamsFromUrdfRefusesAnUnreadableTorsoMass) {
  const std::string path = ::testing::TempDir() + "/torso_mass_comma.urdf";
  std::ofstream(path) << replaced(tron1Text(), "9.585", "9,585");
  EXPECT_THROW((void)trbParamsFromUrdf(RobotModel::fromUrdfFile(path)), std::invalid_argument);
  std::filesystem::remove(path);
}

TEST(UrdfHostileInput, NonFiniteInertialOnRootAndFixedLink) {
  const std::string tron1 = tron1Text();
  expectRefused(replaced(tron1, "ixx=\"0.140110479\"", "ixx=\"nan\""),
                {"link 'base_Link'", "<inertia>", "'ixx'"});
  expectRefused(replaced(tron1, "<origin xyz=\"0.04576 0.00014", "<origin xyz=\"nan 0.00014"),
                {"link 'base_Link'", "<inertial><origin>", "'xyz'"});
  expectRefused(replaced(tron1, "<mass value=\"0.01\"/>", "<mass value=\"inf\"/>"),
                {"link 'limx_imu'", "<mass>", "'value'"});
  expectRefused(replaced(tron1, "izz=\"1e-06\"", "izz=\"-nan\""), {"link 'limx_imu'", "'izz'"});
}

TEST(UrdfHostileInput, HugeJointOriginIsRefused) {
  expectRefused(replaced(tron1Text(), "<origin xyz=\"0.05556 0.105 -0.2602\"",
                         "<origin xyz=\"1e308 0.105 -0.2602\""),
                {"joint 'abad_L_Joint'", "<origin>", "'xyz'", "outside"});
}

TEST(UrdfHostileInput, ValidNumberFormsStillLoad) {
  // Signs, exponents and repeated spaces as urdfdom reads them.
  const std::string xml =
      replaced(replaced(tron1Text(), "<mass value=\"9.585\"/>", "<mass value=\"+9.585e0\"/>"),
               "<axis xyz=\"1.0 0 0\"/>", "<axis xyz=\"  1.0  0 0 \"/>");
  const RobotModel m = RobotModel::fromUrdfString(xml);
  EXPECT_NEAR(m.totalMass(), 22.273, 1e-12);
}

TEST(UrdfHostileInput, LongChainLoadsOnASmallStack) {
  // 1024 links, the most accepted, on a 256 KiB stack: the tree is built without recursion.
  const std::string xml = chain(urdf_limits::kMaxLinks);
  int nv = 0;
  std::string error;
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, 256 * 1024);
  struct Job {
    const std::string* xml;
    int* nv;
    std::string* error;
  } job{&xml, &nv, &error};
  pthread_t thread;
  ASSERT_EQ(pthread_create(
                &thread, &attr,
                [](void* p) -> void* {
                  auto* j = static_cast<Job*>(p);
                  try {
                    *j->nv = RobotModel::fromUrdfString(*j->xml).nv();
                  } catch (const std::exception& e) {
                    *j->error = e.what();
                  }
                  return nullptr;
                },
                &job),
            0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
  EXPECT_EQ(error, "");
  EXPECT_EQ(nv, 6 + urdf_limits::kMaxLinks - 1);
}

TEST(UrdfHostileInput, TooManyLinksAreRefused) {
  expectRefused(chain(5500), {"more than 1024 <link>"});
}

TEST(UrdfHostileInput, DeepNestingIsRefusedBeforeTheXmlParser) {
  std::string xml = "<robot name=\"deep\">";
  for (int k = 0; k < 200000; ++k) xml += "<a>";
  for (int k = 0; k < 200000; ++k) xml += "</a>";
  xml += "</robot>";
  expectRefused(xml, {"nested deeper than 64"});
  // Comments, CDATA and quoted '>' do not count as nesting.
  expectRefused("<robot name=\"r\"><!-- <a><a><a> --><![CDATA[<b><b>]]><link name=\"a>b\"/>",
                {"not well-formed XML"});
}

TEST(UrdfHostileInput, NotARegularFileOrTooLarge) {
  expectRefused("", {"URDF"});
  for (const char* path : {"/dev/zero", "/dev/null", "/tmp"}) {
    try {
      (void)RobotModel::fromUrdfFile(path);
      ADD_FAILURE() << path;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("is not a regular file"), std::string::npos) << e.what();
    }
  }
  const std::string big = ::testing::TempDir() + "/too_large.urdf";
  {
    std::ofstream f(big);
    f << "<robot name=\"big\">";
  }
  std::filesystem::resize_file(big, urdf_limits::kMaxBytes + 1);  // sparse: no data written
  try {
    (void)RobotModel::fromUrdfFile(big);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("over the limit"), std::string::npos) << e.what();
  }
  std::filesystem::remove(big);
  // A regular file whose size stat() does not know (procfs reports 0 bytes).
  try {
    (void)RobotModel::fromUrdfFile("/proc/self/status");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grew while it was read"), std::string::npos) << e.what();
  }
  EXPECT_NE(refusal(std::string(urdf_limits::kMaxBytes + 1, ' ')).find("over the limit"),
            std::string::npos);
}

TEST(UrdfHostileInput, DoctypeIsRefusedAsUnsupported) {
  expectRefused("<?xml version=\"1.0\"?>\n<!DOCTYPE robot>\n" + tron1Text(), {"line 2", "DOCTYPE"});
  expectRefused("<!DOCTYPE robot [<!ENTITY m \"1\">]>" + tron1Text(), {"line 1", "DOCTYPE"});
}

TEST(UrdfHostileInput, BaseFixedToWorldIsRefused) {
  const std::string xml =
      replaced(tron1Text(), "<link name=\"base_Link\">",
               "<link name=\"world\"/><joint name=\"fix\" type=\"fixed\"><parent link=\"world\"/>"
               "<child link=\"base_Link\"/></joint><link name=\"base_Link\">");
  expectRefused(xml, {"root link is 'world'", "joint 'fix'", "floating-base only"});
}

TEST(UrdfHostileInput, CollisionAndLimitValuesAreChecked) {
  const std::string tron1 = tron1Text();
  expectRefused(replaced(tron1, "<box size=\"0.27 0.26 0.19\"/>", "<box size=\"0.27 -1 0.19\"/>"),
                {"link 'base_Link'", "<box>", "'size'"});
  expectRefused(replaced(tron1, "effort=\"80\" velocity=\"15\"", "effort=\"80\" velocity=\"abc\""),
                {"joint 'abad_L_Joint'", "<limit>", "'velocity'"});
  expectRefused(replaced(tron1, "<axis xyz=\"1.0 0 0\"/>", "<axis xyz=\"1.0 0\"/>"),
                {"joint 'abad_L_Joint'", "<axis>", "expected 3"});
}

}  // namespace
}  // namespace pedi::rbd
