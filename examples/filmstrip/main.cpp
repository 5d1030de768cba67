// filmstrip: the Tron1 standing on flat ground with its motors off (zero torque) falls; key
// frames rendered off-screen (EGL, headless) go side by side into one PNG.
//
//   filmstrip [--out DIR] [--frames N] [--duration S] [--size W H]
//
// Writes DIR/filmstrip.png (default out/filmstrip, 6 frames over 1.5 s, 320 x 240 each) and
// prints its path and the cost of a frame (the first one, which compiles the shaders, apart).
#include <Eigen/Core>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pedi/sim/mujoco_sim.hpp"
#include "pedi/sim/offscreen_renderer.hpp"
#include "pedi/wbc/wbc_config.hpp"

int main(int argc, char** argv) {
  std::string out_dir = "out/filmstrip";
  int frames = 6, width = 320, height = 240;
  double duration = 1.5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (a == "--frames" && i + 1 < argc) {
      frames = std::atoi(argv[++i]);
    } else if (a == "--duration" && i + 1 < argc) {
      duration = std::atof(argv[++i]);
    } else if (a == "--size" && i + 2 < argc) {
      width = std::atoi(argv[++i]);
      height = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--out DIR] [--frames N] [--duration S] [--size W H]\n",
                   argv[0]);
      return 2;
    }
  }
  if (frames < 1 || !(duration >= 0.0) || width < 1 || height < 1) {
    std::fprintf(stderr, "filmstrip: frames, size must be >= 1 and the duration >= 0\n");
    return 2;
  }

  const auto robot = pedi::rbd::RobotModel::fromUrdfFile(pedi::sim::sceneFile("tron1.urdf"));
  const pedi::WbcConfig wbc;
  pedi::sim::MujocoSim sim(pedi::sim::sceneFile("scene_flat.xml"), robot);
  sim.reset(pedi::sim::standingConfiguration(robot, wbc.wheel_frames[0], wbc.wheel_radius_m));
  sim.setCommand(pedi::sim::JointCommand::zero(sim.numJoints()));

  pedi::sim::OffscreenRenderer renderer(sim.model(), width, height);
  if (!renderer.available()) {
    std::fprintf(stderr, "filmstrip: no off-screen rendering: %s\n", renderer.why());
    return 1;
  }
  std::printf("filmstrip: %d frames over %.2f s, %d x %d, %s\n", frames, duration, width, height,
              renderer.backend());

  pedi::sim::RenderCamera camera;  // from the robot's left, following the torso over the floor
  Eigen::VectorXd q(7 + sim.numJoints()), v(6 + sim.numJoints());
  std::vector<pedi::sim::RgbImage> strip;
  double first_s = 0.0, rest_s = 0.0;  // the first frame compiles the shaders
  const double dt_frame = frames > 1 ? duration / (frames - 1) : 0.0;
  for (int k = 0; k < frames; ++k) {
    const double t_frame = k * dt_frame;
    while (sim.time() < t_frame - 0.5 * sim.physicsDt()) sim.step();
    sim.trueState(q, v);
    camera.lookat = {q[0], q[1], 0.4};
    char label[32];
    std::snprintf(label, sizeof(label), "t = %.2f s", sim.time());
    const auto t0 = std::chrono::steady_clock::now();
    strip.push_back(renderer.render(sim.model(), sim.data(), camera, label));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    (k == 0 ? first_s : rest_s) += s;
    std::printf("  %s: torso height %.3f m\n", label, q[2]);
  }
  if (frames > 1)
    std::printf("render: first frame %.0f ms, then %.1f ms per frame\n", 1e3 * first_s,
                1e3 * rest_s / (frames - 1));
  else
    std::printf("render: %.0f ms\n", 1e3 * first_s);

  const std::string png = out_dir + "/filmstrip.png";
  if (!pedi::sim::writeFilmstrip(png, strip)) {
    std::fprintf(stderr, "filmstrip: could not write %s\n", png.c_str());
    return 1;
  }
  std::printf("wrote %s\n", png.c_str());
  return 0;
}
