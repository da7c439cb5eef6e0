#include "viewer/viewer_app.h"

#include <SDL.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <numbers>

#include "bus/lcm_shell.h"
#include "viewer/controls.h"
#include "viewer/overlay.h"
#include "viewer/preview.h"
#include "viewer/renderer.h"
#include "viewer/scene.h"
#include "viewer/viewer_lcm.h"
#include "viewer/viewer_state.h"

namespace hexapod::viewer {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct SdlWindow {
  SDL_Window* window = nullptr;
  SDL_GLContext context = nullptr;
  ~SdlWindow() {
    if (context) SDL_GL_DeleteContext(context);
    if (window) SDL_DestroyWindow(window);
    SDL_Quit();
  }
};

// Opens the window with a GL 2.1-compatible context, asking for multisampling and a stencil
// buffer first and falling back to whatever the display offers.
bool OpenWindow(const ViewerOptions& opt, SdlWindow* w) {
  if (SDL_Init(SDL_INIT_VIDEO) != 0) {
    std::cerr << "hexapod-view: cannot open a display: " << SDL_GetError()
              << "\n  (no X server? run under `xvfb-run -a`, or set SDL_VIDEODRIVER=offscreen"
                 " for --screenshot)\n";
    return false;
  }
  const Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE |
                       (opt.screenshot.empty() ? SDL_WINDOW_SHOWN : SDL_WINDOW_HIDDEN);
  for (int attempt = 0; attempt < 3 && !w->context; ++attempt) {
    SDL_GL_ResetAttributes();
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, attempt < 2 ? 24 : 16);
    SDL_GL_SetAttribute(SDL_GL_STENCIL_SIZE, attempt < 2 ? 8 : 0);
    SDL_GL_SetAttribute(SDL_GL_MULTISAMPLEBUFFERS, attempt == 0 ? 1 : 0);
    SDL_GL_SetAttribute(SDL_GL_MULTISAMPLESAMPLES, attempt == 0 ? 4 : 0);
    if (w->window) SDL_DestroyWindow(w->window);
    w->window = SDL_CreateWindow("hexapod-view", SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED,
                                 opt.width, opt.height, flags);
    if (w->window) w->context = SDL_GL_CreateContext(w->window);
  }
  if (!w->context) {
    std::cerr << "hexapod-view: cannot create an OpenGL context: " << SDL_GetError() << "\n";
    return false;
  }
  SDL_GL_SetSwapInterval(opt.screenshot.empty() ? 1 : 0);
  return true;
}

int KeyChar(SDL_Keycode k) {
  if (k == SDLK_ESCAPE) return 27;
  if (k == SDLK_F12) return 's';
  if (k == SDLK_SPACE) return ' ';
  if ((k >= SDLK_a && k <= SDLK_z) || (k >= SDLK_0 && k <= SDLK_9)) return static_cast<int>(k);
  if (k >= SDLK_KP_1 && k <= SDLK_KP_4) return '1' + static_cast<int>(k - SDLK_KP_1);
  return 0;
}

std::string TimestampedName() {
  char buf[64];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "hexapod-view-%Y%m%d-%H%M%S.png", std::localtime(&t));
  return buf;
}

}  // namespace

int RunViewer(const ViewerOptions& opt, const RobotDescription& robot) {
  const RobotKinematics kin(robot);
  std::optional<PreviewPose> preview;
  if (!opt.preview.empty()) preview = MakePreview(kin, opt.preview);  // names checked in main

  ViewerState state;
  std::unique_ptr<lcm::LCM> lcm;
  std::unique_ptr<ViewerLcm> lcm_shell;
  if (!preview) {
    try {
      lcm.reset(bus::OpenLcm(opt.lcm_url));
    } catch (const std::exception& e) {
      std::cerr << "hexapod-view: " << e.what() << "\n";
      return 1;
    }
    lcm_shell = std::make_unique<ViewerLcm>(
        lcm.get(), &state, [] { return bus::MonotonicMicros(); }, bus::RobotChannels(opt.robot));
  }

  SdlWindow sdl;
  if (!OpenWindow(opt, &sdl)) return 1;
  Renderer renderer(opt.font, opt.font_px);
  renderer.SetTerrain(opt.terrain);
  if (!renderer.text_error().empty()) {
    std::cerr << "hexapod-view: overlay text off: " << renderer.text_error() << "\n";
  }

  ViewSettings settings;
  settings.scene.show_ghost = opt.ghost;
  settings.scene.show_contacts = opt.contacts;
  settings.scene.twin_side_by_side = opt.twin_side_by_side;
  settings.show_overlay = opt.overlay;
  settings.show_help = opt.help && opt.screenshot.empty();
  OrbitCamera camera;
  camera.SetPreset(opt.view);
  settings.camera_name = PresetName(opt.view);
  if (!std::isnan(opt.azimuth_deg) || !std::isnan(opt.elevation_deg) ||
      !std::isnan(opt.distance_m)) {
    camera.SetOrbit(std::isnan(opt.azimuth_deg) ? camera.azimuth() : opt.azimuth_deg * kDeg,
                    std::isnan(opt.elevation_deg) ? camera.elevation() : opt.elevation_deg * kDeg,
                    std::isnan(opt.distance_m) ? camera.distance() : opt.distance_m);
    if (!std::isnan(opt.azimuth_deg) || !std::isnan(opt.elevation_deg))
      settings.camera_name = "custom";
  }

  OverlayContext ctx;
  ctx.terrain_path = opt.terrain_path;  // checked against the simulator's settings
  ctx.terrain_hash = opt.terrain_hash;
  if (preview) {
    ctx.note = "preview '" + preview->name + "' (kinematics, no bus): " + preview->description;
    ctx.show_rates = false;
  }

  bus::InstallStopHandlers();
  const int64_t start_us = bus::MonotonicMicros();
  const int64_t frame_us = static_cast<int64_t>(1e6 / std::max(1.0, opt.fps));
  ViewerState frozen;
  int64_t frozen_us = 0;
  bool dragging_orbit = false, dragging_pan = false;

  auto feed_preview = [&](int64_t now) {
    if (!preview) return;
    state.OnJointState(PreviewJointState(*preview, now), now);
    state.OnSimTruth(PreviewTruth(*preview, now), now);
  };
  auto compose = [&](const ViewerState& s, int64_t now, Scene* scene, OverlayText* text) {
    *scene = BuildScene(s, kin, settings.scene, now);
    if (settings.follow && scene->has_robot) camera.set_target(scene->focus);
    ctx.paused = settings.paused;
    ctx.camera_name = settings.camera_name;
    text->top.clear();
    text->bottom.clear();
    if (settings.show_overlay) text->top = BuildOverlay(s, now, ctx);
    if (settings.show_overlay && settings.show_help) text->bottom = HelpLines();
    if (!scene->has_robot && settings.show_overlay) {
      text->top.push_back({"waiting for HEXAPOD_JOINT_STATE ...", Rgba{1.0f, 0.8f, 0.25f, 1.0f}});
    }
  };

  if (!opt.screenshot.empty()) {
    // Listen for --after seconds, then render once off-screen.
    const int64_t until = start_us + static_cast<int64_t>(opt.after_s * 1e6);
    for (int64_t now = bus::MonotonicMicros(); now < until && !bus::StopRequested();
         now = bus::MonotonicMicros()) {
      SDL_Event e;
      while (SDL_PollEvent(&e)) {
      }
      feed_preview(now);
      const int wait_ms = static_cast<int>(std::min<int64_t>(50, (until - now) / 1000 + 1));
      if (lcm_shell) {
        lcm_shell->HandlePending(wait_ms);
      } else {
        SDL_Delay(wait_ms);
      }
    }
    const int64_t now = bus::MonotonicMicros();
    feed_preview(now);
    Scene scene;
    OverlayText text;
    compose(state, now, &scene, &text);
    if (opt.require_robot && !scene.has_robot) {
      std::cerr << "hexapod-view: nothing to draw after " << opt.after_s
                << " s (no HEXAPOD_JOINT_STATE or HEXAPOD_JOINT_CMD); no screenshot written\n";
      return 3;
    }
    try {
      WritePng(opt.screenshot, renderer.RenderToImage(scene, camera, text, opt.width, opt.height));
    } catch (const std::exception& e) {
      std::cerr << "hexapod-view: " << e.what() << "\n";
      return 1;
    }
    std::cerr << "hexapod-view: wrote " << opt.screenshot << " (" << opt.width << "x" << opt.height
              << ", " << Renderer::GlInfo() << "); received: joint states sim "
              << state.stats(Channel::kJointStateSim).received << ", hardware "
              << state.stats(Channel::kJointStateHardware).received << ", truth "
              << state.stats(Channel::kSimTruth).received << ", commands "
              << state.stats(Channel::kJointCmd).received << ", gait status "
              << state.stats(Channel::kGaitStatus).received << "; rejected "
              << state.TotalRejected() << "\n";
    return 0;
  }

  int64_t frames = 0, draw_us_total = 0;
  while (!settings.quit && !bus::StopRequested()) {
    const int64_t frame_start = bus::MonotonicMicros();
    SDL_Event e;
    int w = opt.width, h = opt.height;
    SDL_GL_GetDrawableSize(sdl.window, &w, &h);
    while (SDL_PollEvent(&e)) {
      switch (e.type) {
        case SDL_QUIT:
          settings.quit = true;
          break;
        case SDL_KEYDOWN: {
          const bool was_paused = settings.paused;
          ApplyKey(KeyChar(e.key.keysym.sym), &settings, &camera);
          if (settings.paused && !was_paused) {
            frozen = state;
            frozen_us = frame_start;
          }
          break;
        }
        case SDL_MOUSEBUTTONDOWN:
          if (e.button.button == SDL_BUTTON_LEFT) dragging_orbit = true;
          if (e.button.button == SDL_BUTTON_RIGHT || e.button.button == SDL_BUTTON_MIDDLE) {
            dragging_pan = true;
          }
          break;
        case SDL_MOUSEBUTTONUP:
          if (e.button.button == SDL_BUTTON_LEFT) dragging_orbit = false;
          if (e.button.button == SDL_BUTTON_RIGHT || e.button.button == SDL_BUTTON_MIDDLE) {
            dragging_pan = false;
          }
          break;
        case SDL_MOUSEMOTION:
          if (dragging_orbit) {
            camera.Orbit(e.motion.xrel, e.motion.yrel);
            settings.camera_name = "free";
          } else if (dragging_pan) {
            camera.Pan(e.motion.xrel, e.motion.yrel, h);
            settings.follow = false;
            settings.camera_name = "free";
          }
          break;
        case SDL_MOUSEWHEEL:
          camera.Zoom(e.wheel.y);
          break;
      }
    }
    feed_preview(frame_start);
    const bool paused = settings.paused;
    Scene scene;
    OverlayText text;
    compose(paused ? frozen : state, paused ? frozen_us : frame_start, &scene, &text);
    if (settings.screenshot_requested) {
      settings.screenshot_requested = false;
      const std::string name = TimestampedName();
      try {
        WritePng(name, renderer.RenderToImage(scene, camera, text, w, h));
        std::cerr << "hexapod-view: wrote " << name << "\n";
      } catch (const std::exception& ex) {
        std::cerr << "hexapod-view: screenshot failed: " << ex.what() << "\n";
      }
    }
    const int64_t draw_start = bus::MonotonicMicros();
    renderer.Draw(scene, camera, text, w, h);
    SDL_GL_SwapWindow(sdl.window);
    draw_us_total += bus::MonotonicMicros() - draw_start;
    ++frames;
    // Spend the rest of the frame waiting for messages.
    const int64_t left_us = frame_us - (bus::MonotonicMicros() - frame_start);
    const int wait_ms = static_cast<int>(std::max<int64_t>(0, left_us / 1000));
    if (lcm_shell) {
      lcm_shell->HandlePending(wait_ms);
    } else if (wait_ms > 0) {
      SDL_Delay(wait_ms);
    }
  }
  const double run_s = (bus::MonotonicMicros() - start_us) * 1e-6;
  if (frames > 0) {
    std::fprintf(
        stderr,
        "hexapod-view: %lld frames in %.1f s (%.1f fps), draw+swap %.1f ms mean, %dx%d, %s\n",
        static_cast<long long>(frames), run_s, frames / run_s, draw_us_total * 1e-3 / frames,
        opt.width, opt.height, Renderer::GlInfo().c_str());
  }
  return 0;
}

}  // namespace hexapod::viewer
