// Off-screen rendering of the MuJoCo scene (EGL, headless): the standing robot is in the picture,
// bare floor is not; tiling and image files.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "pedi/sim/mujoco_sim.hpp"
#include "pedi/sim/offscreen_renderer.hpp"
#include "pedi/wbc/wbc_config.hpp"

namespace pedi {
namespace {

constexpr int kW = 320, kH = 240;

struct Scene {
  rbd::RobotModel robot = rbd::RobotModel::fromUrdfFile(sim::sceneFile("tron1.urdf"));
  std::unique_ptr<sim::MujocoSim> sim;
  Scene() {
    sim = std::make_unique<sim::MujocoSim>(sim::sceneFile("scene_flat.xml"), robot);
    const WbcConfig wbc;
    sim->reset(sim::standingConfiguration(robot, wbc.wheel_frames[0], wbc.wheel_radius_m));
  }
};

#define SKIP_IF_UNAVAILABLE(renderer) \
  if (!(renderer).available())        \
  GTEST_SKIP() << "off-screen rendering unavailable: " << (renderer).why()

// Pixels darker than the lit floor in every channel: the robot's near-black wheels.
int darkPixels(const std::vector<unsigned char>& rgb) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
    if (rgb[i] < 70 && rgb[i + 1] < 70 && rgb[i + 2] < 70) ++n;
  return n;
}

// Grey-level variance of the centre third of the picture.
double centreVariance(const std::vector<unsigned char>& rgb, int w, int h) {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int r = h / 3; r < 2 * h / 3; ++r)
    for (int c = w / 3; c < 2 * w / 3; ++c) {
      const std::size_t i = 3 * (static_cast<std::size_t>(r) * w + c);
      const double g = (rgb[i] + rgb[i + 1] + rgb[i + 2]) / 3.0;
      sum += g;
      sum2 += g * g;
      ++n;
    }
  const double mean = sum / n;
  return sum2 / n - mean * mean;
}

TEST(OffscreenRenderer, StandingRobotIsInThePictureAndBareFloorIsPlain) {
  Scene s;
  sim::OffscreenRenderer renderer(s.sim->model(), kW, kH);
  SKIP_IF_UNAVAILABLE(renderer);
  EXPECT_STREQ(renderer.why(), "");
  EXPECT_STRNE(renderer.backend(), "");

  std::vector<unsigned char> rgb;
  ASSERT_TRUE(renderer.render(s.sim->model(), s.sim->data(), sim::RenderCamera{}, rgb));
  ASSERT_EQ(rgb.size(), 3u * kW * kH);
  const int dark = darkPixels(rgb);
  EXPECT_GT(dark, kW * kH / 100) << "the wheels should cover over 1 % of the picture";
  EXPECT_LT(dark, kW * kH / 3);
  EXPECT_GT(centreVariance(rgb, kW, kH), 200.0);

  // Looking straight down at the floor 10 m away: no robot, hardly any structure.
  sim::RenderCamera floor;
  floor.lookat = {10.0, 10.0, 0.0};
  floor.distance = 1.0;
  floor.elevation = -90.0;
  std::vector<unsigned char> bare;
  ASSERT_TRUE(renderer.render(s.sim->model(), s.sim->data(), floor, bare));
  EXPECT_EQ(darkPixels(bare), 0);
  EXPECT_LT(centreVariance(bare, kW, kH), 20.0);
}

TEST(OffscreenRenderer, SameStateGivesTheSamePictureAndALabelChangesTheCorner) {
  Scene s;
  sim::OffscreenRenderer renderer(s.sim->model(), kW, kH);
  SKIP_IF_UNAVAILABLE(renderer);
  const sim::RgbImage a = renderer.render(s.sim->model(), s.sim->data(), sim::RenderCamera{});
  const sim::RgbImage b = renderer.render(s.sim->model(), s.sim->data(), sim::RenderCamera{});
  const sim::RgbImage c =
      renderer.render(s.sim->model(), s.sim->data(), sim::RenderCamera{}, "t = 1.25 s");
  ASSERT_EQ(a.width, kW);
  ASSERT_EQ(a.height, kH);
  EXPECT_EQ(a.rgb, b.rgb);
  // The label sits in the top-left corner (row 0 is the top); the rest is unchanged.
  int corner = 0, elsewhere = 0;
  for (int r = 0; r < kH; ++r)
    for (int col = 0; col < kW; ++col) {
      const std::size_t i = 3 * (static_cast<std::size_t>(r) * kW + col);
      const bool differs = a.rgb[i] != c.rgb[i] || a.rgb[i + 1] != c.rgb[i + 1];
      if (differs) ++(r < 40 && col < 160 ? corner : elsewhere);
    }
  EXPECT_GT(corner, 20);
  EXPECT_EQ(elsewhere, 0);
}

TEST(OffscreenRenderer, SeveralRenderersShareTheDisplay) {
  Scene s;
  auto first = std::make_unique<sim::OffscreenRenderer>(s.sim->model(), kW, kH);
  SKIP_IF_UNAVAILABLE(*first);
  sim::OffscreenRenderer second(s.sim->model(), 160, 120);
  ASSERT_TRUE(second.available()) << second.why();
  const sim::RgbImage before = first->render(s.sim->model(), s.sim->data(), sim::RenderCamera{});
  EXPECT_EQ(second.render(s.sim->model(), s.sim->data(), sim::RenderCamera{}).width, 160);
  EXPECT_EQ(first->render(s.sim->model(), s.sim->data(), sim::RenderCamera{}).rgb, before.rgb);
  first.reset();  // the second keeps working after the first is gone
  const sim::RgbImage small = second.render(s.sim->model(), s.sim->data(), sim::RenderCamera{});
  ASSERT_EQ(small.rgb.size(), 3u * 160 * 120);
  EXPECT_GT(darkPixels(small.rgb), 160 * 120 / 100);
}

TEST(OffscreenRenderer, RejectsAnotherModelAndBadArguments) {
  Scene s;
  EXPECT_THROW(sim::OffscreenRenderer(nullptr, kW, kH), std::invalid_argument);
  EXPECT_THROW(sim::OffscreenRenderer(s.sim->model(), 0, kH), std::invalid_argument);
  sim::OffscreenRenderer renderer(s.sim->model(), kW, kH);
  SKIP_IF_UNAVAILABLE(renderer);
  sim::MujocoSim desk(sim::sceneFile("scene_desk.xml"), s.robot);
  std::vector<unsigned char> rgb;
  EXPECT_THROW(renderer.render(desk.model(), desk.data(), sim::RenderCamera{}, rgb),
               std::invalid_argument);
}

sim::RgbImage solid(int w, int h, unsigned char r, unsigned char g, unsigned char b) {
  sim::RgbImage im{w, h, {}};
  for (int i = 0; i < w * h; ++i) im.rgb.insert(im.rgb.end(), {r, g, b});
  return im;
}

TEST(Filmstrip, TilesFramesInAGridWithGaps) {
  const std::vector<sim::RgbImage> frames = {solid(3, 2, 255, 0, 0), solid(3, 2, 0, 255, 0),
                                             solid(2, 1, 0, 0, 255)};
  const sim::RgbImage row = sim::tileImages(frames, 0, 1, 7);
  EXPECT_EQ(row.width, 3 * 3 + 4);
  EXPECT_EQ(row.height, 2 + 2);
  auto at = [](const sim::RgbImage& im, int x, int y) {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * im.width + x);
    return std::array<int, 3>{im.rgb[i], im.rgb[i + 1], im.rgb[i + 2]};
  };
  EXPECT_EQ(at(row, 0, 0), (std::array<int, 3>{7, 7, 7}));
  EXPECT_EQ(at(row, 1, 1), (std::array<int, 3>{255, 0, 0}));
  EXPECT_EQ(at(row, 5, 2), (std::array<int, 3>{0, 255, 0}));
  EXPECT_EQ(at(row, 9, 1), (std::array<int, 3>{0, 0, 255}));
  EXPECT_EQ(at(row, 9, 2), (std::array<int, 3>{7, 7, 7}));  // below the smaller frame

  const sim::RgbImage grid = sim::tileImages(frames, 2, 1, 7);
  EXPECT_EQ(grid.width, 2 * 3 + 3);
  EXPECT_EQ(grid.height, 2 * 2 + 3);
  EXPECT_EQ(at(grid, 1, 4), (std::array<int, 3>{0, 0, 255}));
  EXPECT_TRUE(sim::tileImages({}).rgb.empty());
}

TEST(Filmstrip, WritesPpmAndPng) {
  const std::string dir = testing::TempDir() + "pedi_filmstrip_test";
  std::filesystem::remove_all(dir);
  const sim::RgbImage im = solid(4, 3, 10, 20, 30);
  ASSERT_TRUE(sim::writePpm(dir + "/a.ppm", im));
  std::ifstream in(dir + "/a.ppm", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes.substr(0, 11), "P6\n4 3\n255\n");
  EXPECT_EQ(bytes.size(), 11u + 36u);
  EXPECT_FALSE(sim::writePpm(dir + "/b.ppm", sim::RgbImage{4, 3, {}}));

  if (!sim::writeFilmstrip(dir + "/strip.png", {im, im})) GTEST_SKIP() << "no Python/matplotlib";
  std::ifstream png(dir + "/strip.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_FALSE(std::filesystem::exists(dir + "/strip.png.ppm"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pedi
