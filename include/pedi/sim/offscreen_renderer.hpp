#pragma once
// Off-screen pictures of a MuJoCo scene (target pedipulation::sim), headless: MuJoCo's renderer
// in an EGL context of Mesa's surfaceless platform (software llvmpipe when there is no GPU).
// See docs/simulation.md, "Rendering".
//
//   pedi::sim::OffscreenRenderer renderer(sim.model(), 320, 240);
//   if (!renderer.available()) std::printf("no rendering: %s\n", renderer.why());
//   std::vector<pedi::sim::RgbImage> frames;
//   frames.push_back(renderer.render(sim.model(), sim.data(), camera, "t = 0.0 s"));
//   pedi::sim::writeFilmstrip("out/filmstrip.png", frames);
//
// A renderer is used by one thread at a time; it makes its own context current in each call.
#include <array>
#include <memory>
#include <string>
#include <vector>

struct mjModel_;
struct mjData_;

namespace pedi::sim {

/// A free camera orbiting a point (MuJoCo's mjvCamera of type mjCAMERA_FREE).
struct RenderCamera {
  std::array<double, 3> lookat{0.0, 0.0, 0.45};  ///< [m], world frame
  double distance = 2.2;                         ///< [m] from lookat
  /// [deg] about world z; 90 looks along +y: the side view of a robot heading along +x,
  /// which moves to the right of the picture.
  double azimuth = 90.0;
  double elevation = -15.0;  ///< [deg]; negative looks down
};

/// 8-bit RGB pixels, row-major with the top row first (3 * width * height bytes).
struct RgbImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

/// Picture quality; the defaults suit software rendering (llvmpipe).
struct RenderOptions {
  int msaa_samples = 4;  ///< multisample anti-aliasing; 0 turns it off (about twice as fast)
  /// Side of the shadow map [px] (0: no shadows); MuJoCo's default 4096 looks the same at
  /// these sizes and costs more.
  int shadow_map_px = 1024;
};

class OffscreenRenderer {
 public:
  /// Creates the GL context and uploads the model's meshes and textures for `width` x `height`
  /// pictures (the model itself is left as it is). Never throws on a missing display or
  /// driver: available() then says false and why() says what failed. Throws
  /// std::invalid_argument for a null model, a size < 1 or negative options.
  OffscreenRenderer(const mjModel_* model, int width = 640, int height = 480,
                    const RenderOptions& options = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  bool available() const;
  /// Why the renderer is unavailable; "" when it is available.
  const char* why() const;
  /// The platform and GL renderer in use (e.g. "EGL surfaceless, llvmpipe (LLVM 15.0.6, 256
  /// bits)"); "" when unavailable.
  const char* backend() const;
  int width() const { return width_; }
  int height() const { return height_; }

  /// Draws the state in `data` (positions as they are: call mj_forward or step first) of the
  /// model given to the constructor, with `label` in the top-left corner when not empty. Fills
  /// `rgb` with width() x height() pixels (RgbImage layout) and returns true; returns false and
  /// leaves `rgb` empty when the renderer is unavailable.
  bool render(const mjModel_* model, mjData_* data, const RenderCamera& camera,
              std::vector<unsigned char>& rgb, const std::string& label = "");
  /// The same as an image (empty when unavailable).
  RgbImage render(const mjModel_* model, mjData_* data, const RenderCamera& camera,
                  const std::string& label = "");

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

/// Frames side by side in a grid of `columns` (0: one row), `gap_px` background pixels apart
/// and around; frames may differ in size (cells take the largest). Empty for no frames.
RgbImage tileImages(const std::vector<RgbImage>& frames, int columns = 0, int gap_px = 4,
                    unsigned char background = 255);

/// Writes a binary PPM (P6) file, creating the parent folders. False when it cannot.
bool writePpm(const std::string& path, const RgbImage& image);

/// Writes a PNG file: the image goes to `path` with ".ppm" appended and Python (numpy and
/// matplotlib) converts it. False, with a message on stderr, when Python or
/// matplotlib is missing; the PPM file stays either way.
bool writePng(const std::string& path, const RgbImage& image);

/// tileImages() then writePng(): a filmstrip of key frames in one PNG file.
bool writeFilmstrip(const std::string& png_path, const std::vector<RgbImage>& frames,
                    int columns = 0);

}  // namespace pedi::sim
