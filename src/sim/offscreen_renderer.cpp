#include "pedi/sim/offscreen_renderer.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "pedi/sim/closed_loop.hpp"

#if defined(PEDI_HAVE_EGL)
#define EGL_NO_X11
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

namespace pedi::sim {

namespace {

#if defined(PEDI_HAVE_EGL)

// The few GL enums needed to ask the context what it is (no GL headers or library needed:
// MuJoCo loads the GL functions itself, through the current context).
constexpr unsigned kGlVendor = 0x1F00, kGlRenderer = 0x1F01, kGlVersion = 0x1F02,
                   kGlExtensions = 0x1F03;
using GlGetStringFn = const unsigned char* (*)(unsigned);

std::string eglErrorText(const char* what) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%s (EGL error 0x%04x)", what,
                static_cast<unsigned>(eglGetError()));
  return buf;
}

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + n, name)) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

// One EGL display for the process, initialised on first use and terminated with its last user:
// eglTerminate would pull the display from under every other renderer's context.
struct SharedDisplay {
  std::mutex mutex;
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;
  int users = 0;
};
SharedDisplay& sharedDisplay() {
  static SharedDisplay shared;
  return shared;
}

// Mesa's surfaceless platform first (no X server, no GPU needed: llvmpipe renders in software),
// then the first EGL device, then the default display.
EGLDisplay acquireDisplay(std::string& platform, std::string& why) {
  SharedDisplay& s = sharedDisplay();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.users > 0) {
    ++s.users;
    platform = s.platform;
    return s.display;
  }
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  std::string tried;
  auto initialise = [&](EGLDisplay d, const char* name) {
    if (d == EGL_NO_DISPLAY) {
      tried += std::string(tried.empty() ? "" : "; ") + name + ": no display";
      return false;
    }
    EGLint major = 0, minor = 0;
    if (eglInitialize(d, &major, &minor) != EGL_TRUE) {
      tried += std::string(tried.empty() ? "" : "; ") + eglErrorText(name);
      return false;
    }
    s.display = d;
    s.platform = name;
    return true;
  };
  bool ok = false;
  if (getPlatformDisplay && hasExtension(client, "EGL_MESA_platform_surfaceless")) {
    ok = initialise(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                    "EGL surfaceless");
  } else {
    tried = "no EGL surfaceless platform (Mesa's EGL, libegl-mesa0, is not installed?)";
  }
  if (!ok && getPlatformDisplay && hasExtension(client, "EGL_EXT_platform_device")) {
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT device = nullptr;
    EGLint count = 0;
    if (queryDevices && queryDevices(1, &device, &count) == EGL_TRUE && count > 0) {
      ok = initialise(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr), "EGL device");
    }
  }
  if (!ok) ok = initialise(eglGetDisplay(EGL_DEFAULT_DISPLAY), "EGL default display");
  if (!ok) {
    why = "no EGL display could be initialised: " + tried;
    return EGL_NO_DISPLAY;
  }
  s.users = 1;
  platform = s.platform;
  return s.display;
}

void releaseDisplay() {
  SharedDisplay& s = sharedDisplay();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.users > 0 && --s.users == 0) {
    eglTerminate(s.display);
    s.display = EGL_NO_DISPLAY;
  }
}

// "4.5 (Compatibility Profile) Mesa 22.3.6" -> 45
int glVersion(const unsigned char* text) {
  int major = 0, minor = 0;
  if (!text || std::sscanf(reinterpret_cast<const char*>(text), "%d.%d", &major, &minor) != 2)
    return 0;
  return 10 * major + minor;
}

#endif  // PEDI_HAVE_EGL

}  // namespace

struct OffscreenRenderer::Impl {
  std::string why, backend;
  bool ok = false;
  const mjModel* model = nullptr;  // during create() only
  // What the context holds of the model, by index: render() checks its model against them.
  std::array<int, 5> counts{};
#if defined(PEDI_HAVE_EGL)
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;  // a pbuffer, only where surfaceless contexts are not
#endif
  bool scene_made = false, context_made = false;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext con;
  std::vector<unsigned char> bottom_up;  // mjr_readPixels' row order

  bool makeCurrent() {
#if defined(PEDI_HAVE_EGL)
    // The bound API is per thread (and selects what eglGetCurrentContext answers).
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) return false;
    if (eglGetCurrentContext() == context) return true;
    return eglMakeCurrent(display, surface, surface, context) == EGL_TRUE;
#else
    return false;
#endif
  }

  void create(int width, int height, const RenderOptions& options);
  void destroy();
};

void OffscreenRenderer::Impl::create(int width, int height, const RenderOptions& options) {
#if defined(PEDI_HAVE_EGL)
  display = acquireDisplay(backend, why);
  if (display == EGL_NO_DISPLAY) return;

  // clang-format off
  const EGLint with_pbuffer[] = {
      EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
      EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
      EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
      EGL_NONE};
  // clang-format on
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(display, with_pbuffer, &config, 1, &count) != EGL_TRUE || count < 1) {
    why = eglErrorText("no EGL config with 8-bit RGBA, 24-bit depth and desktop OpenGL");
    return;
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    why = eglErrorText("EGL cannot bind desktop OpenGL");
    return;
  }
  // No attributes: a compatibility-profile context, which MuJoCo 2.2's fixed-function renderer
  // needs.
  context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) {
    why = eglErrorText("eglCreateContext failed");
    return;
  }
  // MuJoCo draws into its own framebuffer object, so no surface is needed where the display
  // allows surfaceless contexts; elsewhere a small pbuffer stands in.
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
    const EGLint size[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, size);
    if (surface == EGL_NO_SURFACE ||
        eglMakeCurrent(display, surface, surface, context) != EGL_TRUE) {
      why = eglErrorText("eglMakeCurrent failed");
      return;
    }
  }

  // mjr_makeContext ends the process (mju_error) on a GL it cannot use: check first.
  auto getString = reinterpret_cast<GlGetStringFn>(eglGetProcAddress("glGetString"));
  if (!getString) {
    why = "the EGL context has no glGetString";
    return;
  }
  const int version = glVersion(getString(kGlVersion));
  const char* extensions = reinterpret_cast<const char*>(getString(kGlExtensions));
  if (version < 15 || (version < 30 && !hasExtension(extensions, "GL_ARB_framebuffer_object"))) {
    why = "the OpenGL context lacks OpenGL 1.5 with framebuffer objects, which MuJoCo needs";
    return;
  }
  const unsigned char* renderer = getString(kGlRenderer);
  const unsigned char* vendor = getString(kGlVendor);
  backend += ", ";
  backend += renderer ? reinterpret_cast<const char*>(renderer) : "unknown renderer";
  if (vendor) backend += std::string(" (") + reinterpret_cast<const char*>(vendor) + ")";

  mjv_defaultScene(&scene);
  mjv_defaultCamera(&camera);
  mjv_defaultOption(&option);
  mjr_defaultContext(&con);
  mjv_makeScene(model, &scene, 2000);
  scene_made = true;
  // The off-screen buffer takes its size and quality from the model's visual settings: a
  // shallow copy with those asked for leaves the caller's model as it is.
  mjModel sized = *model;
  sized.vis.global.offwidth = width;
  sized.vis.global.offheight = height;
  sized.vis.quality.offsamples = options.msaa_samples;
  sized.vis.quality.shadowsize = options.shadow_map_px;
  mjr_makeContext(&sized, &con, mjFONTSCALE_100);
  context_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  if (con.currentBuffer != mjFB_OFFSCREEN || con.offWidth < width || con.offHeight < height) {
    why = "MuJoCo could not set up its off-screen framebuffer";
    return;
  }
  camera.type = mjCAMERA_FREE;
  bottom_up.resize(3 * static_cast<std::size_t>(width) * height);
  ok = true;
#else
  (void)width;
  (void)height;
  (void)options;
  why = "pedipulation_sim was built without EGL (CMake found no libEGL; install libegl-dev)";
#endif
}

void OffscreenRenderer::Impl::destroy() {
#if defined(PEDI_HAVE_EGL)
  if (display == EGL_NO_DISPLAY) return;
  if (context != EGL_NO_CONTEXT && makeCurrent()) {
    if (context_made) mjr_freeContext(&con);
  }
  if (scene_made) mjv_freeScene(&scene);
  if (eglGetCurrentContext() == context)
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
  if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
  releaseDisplay();
  display = EGL_NO_DISPLAY;
#endif
}

OffscreenRenderer::OffscreenRenderer(const mjModel_* model, int width, int height,
                                     const RenderOptions& options)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (!model) throw std::invalid_argument("OffscreenRenderer: null model");
  if (width < 1 || height < 1) throw std::invalid_argument("OffscreenRenderer: size < 1");
  if (options.msaa_samples < 0 || options.shadow_map_px < 0)
    throw std::invalid_argument("OffscreenRenderer: negative options");
  impl_->model = model;
  impl_->counts = {model->ngeom, model->nmesh, model->ntex, model->nhfield, model->nskin};
  impl_->create(width, height, options);
  impl_->model = nullptr;
  if (!impl_->ok) {
    impl_->destroy();
    impl_->backend.clear();
  }
}

OffscreenRenderer::~OffscreenRenderer() { impl_->destroy(); }

bool OffscreenRenderer::available() const { return impl_->ok; }
const char* OffscreenRenderer::why() const { return impl_->why.c_str(); }
const char* OffscreenRenderer::backend() const { return impl_->backend.c_str(); }

bool OffscreenRenderer::render(const mjModel_* model, mjData_* data, const RenderCamera& camera,
                               std::vector<unsigned char>& rgb, const std::string& label) {
  rgb.clear();
  if (!impl_->ok) return false;
  if (!model || !data ||
      impl_->counts !=
          std::array<int, 5>{model->ngeom, model->nmesh, model->ntex, model->nhfield, model->nskin})
    throw std::invalid_argument("OffscreenRenderer::render: not the model it was made for");
  if (!impl_->makeCurrent()) return false;
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->con);
  mjvCamera& cam = impl_->camera;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = camera.lookat[i];
  cam.distance = camera.distance;
  cam.azimuth = camera.azimuth;
  cam.elevation = camera.elevation;
  mjv_updateScene(model, data, &impl_->option, nullptr, &cam, mjCAT_ALL, &impl_->scene);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &impl_->scene, &impl_->con);
  if (!label.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, label.c_str(), nullptr, &impl_->con);
  mjr_readPixels(impl_->bottom_up.data(), nullptr, viewport, &impl_->con);
  const std::size_t row = 3 * static_cast<std::size_t>(width_);
  rgb.resize(row * height_);
  for (int r = 0; r < height_; ++r)
    std::memcpy(rgb.data() + row * r, impl_->bottom_up.data() + row * (height_ - 1 - r), row);
  return true;
}

RgbImage OffscreenRenderer::render(const mjModel_* model, mjData_* data, const RenderCamera& camera,
                                   const std::string& label) {
  RgbImage image;
  if (render(model, data, camera, image.rgb, label)) {
    image.width = width_;
    image.height = height_;
  }
  return image;
}

RgbImage tileImages(const std::vector<RgbImage>& frames, int columns, int gap_px,
                    unsigned char background) {
  RgbImage out;
  if (frames.empty()) return out;
  const int n = static_cast<int>(frames.size());
  const int cols = columns > 0 ? std::min(columns, n) : n;
  const int rows = (n + cols - 1) / cols;
  const int gap = std::max(gap_px, 0);
  int cell_w = 0, cell_h = 0;
  for (const RgbImage& f : frames) {
    cell_w = std::max(cell_w, f.width);
    cell_h = std::max(cell_h, f.height);
  }
  out.width = cols * cell_w + (cols + 1) * gap;
  out.height = rows * cell_h + (rows + 1) * gap;
  out.rgb.assign(3 * static_cast<std::size_t>(out.width) * out.height, background);
  for (int i = 0; i < n; ++i) {
    const RgbImage& f = frames[i];
    if (f.rgb.size() != 3 * static_cast<std::size_t>(f.width) * f.height) continue;
    const int x0 = gap + (i % cols) * (cell_w + gap), y0 = gap + (i / cols) * (cell_h + gap);
    for (int r = 0; r < f.height; ++r) {
      std::memcpy(out.rgb.data() + 3 * (static_cast<std::size_t>(y0 + r) * out.width + x0),
                  f.rgb.data() + 3 * static_cast<std::size_t>(r) * f.width, 3 * f.width);
    }
  }
  return out;
}

bool writePpm(const std::string& path, const RgbImage& image) {
  if (image.width < 1 || image.height < 1 ||
      image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * image.height)
    return false;
  const std::filesystem::path p(path);
  std::error_code ec;
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  std::fprintf(f, "P6\n%d %d\n255\n", image.width, image.height);
  const bool ok = std::fwrite(image.rgb.data(), 1, image.rgb.size(), f) == image.rgb.size();
  return std::fclose(f) == 0 && ok;
}

namespace {
/// Runs `python3 script args` with Debian's /usr/bin/python3 when present (the interpreter with
/// python3-matplotlib and numpy); false, with a message, when matplotlib is missing.
bool runPythonScript(const std::string& script, const std::string& args) {
  const char* py = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string check = std::string(py) + " -c 'import matplotlib' >/dev/null 2>&1";
  if (std::system(check.c_str()) != 0) {
    std::fprintf(stderr, "png skipped: %s has no matplotlib (apt-get install python3-matplotlib)\n",
                 py);
    return false;
  }
  const std::string cmd = std::string(py) + " " + script + " " + args;
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

bool writePng(const std::string& path, const RgbImage& image) {
  const std::string ppm = path + ".ppm";
  if (!writePpm(ppm, image)) {
    std::fprintf(stderr, "writePng: cannot write %s\n", ppm.c_str());
    return false;
  }
  const std::string script = std::string(PEDI_SIM_SCRIPTS_DIR) + "/ppm_to_png.py";
  if (!runPythonScript(script, "'" + ppm + "' '" + path + "'")) {
    std::fprintf(stderr, "writePng: %s not converted, the frames are in %s\n", path.c_str(),
                 ppm.c_str());
    return false;
  }
  std::error_code ec;
  std::filesystem::remove(ppm, ec);
  return true;
}

bool writeFilmstrip(const std::string& png_path, const std::vector<RgbImage>& frames, int columns) {
  return writePng(png_path, tileImages(frames, columns));
}

}  // namespace pedi::sim
