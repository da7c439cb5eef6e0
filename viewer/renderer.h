#pragma once

// OpenGL drawing of a Scene: sky, ground grid (tilted onto a slope), the terrain's boxes and
// rough ground, planar shadows, the robots (solid, then the
// translucent command ghost), foot contacts and the text overlay. Uses the fixed-function
// pipeline (OpenGL 2.1 or a compatibility profile) and GLU quadrics; off-screen rendering for
// screenshots uses framebuffer objects (OpenGL 3.0). Needs a current context.

#include <memory>
#include <string>
#include <vector>

#include "viewer/camera.h"
#include "viewer/image.h"
#include "viewer/overlay.h"
#include "viewer/scene.h"
#include "viewer/terrain_mesh.h"

typedef struct GLUquadric GLUquadric;

namespace hexapod::viewer {

class TextRenderer;

/// Text drawn over the scene: `top` at the top-left corner, `bottom` at the bottom-left.
struct OverlayText {
  std::vector<OverlayLine> top;
  std::vector<OverlayLine> bottom;
};

class Renderer {
 public:
  /// `font_path`/`font_px`: the overlay's TrueType font. A font that cannot be opened leaves
  /// the overlay out (text_error() says why); the scene is still drawn.
  Renderer(const std::string& font_path, int font_px);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws into the current framebuffer, viewport `width` x `height` pixels.
  void Draw(const Scene& scene, const OrbitCamera& camera, const OverlayText& text, int width,
            int height);

  /// Draws into an off-screen framebuffer of `width` x `height` (4x multisampled when the
  /// driver allows) and returns its pixels, top row first. Throws std::runtime_error when
  /// the driver has no usable framebuffer objects.
  Image RenderToImage(const Scene& scene, const OrbitCamera& camera, const OverlayText& text,
                      int width, int height);

  /// The ground to draw from now on (terrain/terrain.h); the default is the plane z = 0.
  void SetTerrain(const Terrain& terrain);

  const std::string& text_error() const { return text_error_; }
  /// "vendor / renderer / version" of the current context.
  static std::string GlInfo();

 private:
  void DrawBackground();
  void DrawGround(const Eigen::Vector3d& focus);
  void DrawRobot(const RobotFigure& figure, bool shadow);
  void DrawTerrain();
  void DrawContacts(const std::vector<ContactMarker>& contacts);
  void DrawOverlay(const OverlayText& text, int width, int height);
  void Capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);
  void Sphere(const Eigen::Vector3d& c, double radius);

  GLUquadric* quadric_ = nullptr;
  unsigned lists_ = 0;  // display lists: unit sphere, unit cylinder
  Terrain terrain_;
  unsigned terrain_list_ = 0;  // display list of TerrainMesh(terrain_), 0 = none
  std::unique_ptr<TextRenderer> text_;
  std::string text_error_;
};

}  // namespace hexapod::viewer
