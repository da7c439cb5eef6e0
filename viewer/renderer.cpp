#include "viewer/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "viewer/text_renderer.h"

namespace hexapod::viewer {
namespace {

constexpr int kSlices = 20;  // facets round a link; llvmpipe draws ~50 k triangles per frame
// Direction towards the sun (world), for lighting and the planar shadows.
const Eigen::Vector3d kSun = Eigen::Vector3d(0.45, 0.30, 1.0).normalized();
constexpr float kSkyTop[3] = {0.55f, 0.68f, 0.84f};
constexpr float kSkyBottom[3] = {0.86f, 0.89f, 0.92f};

void SetColour(const Rgba& c, float alpha_scale = 1.0f) {
  glColor4f(c.r, c.g, c.b, c.a * alpha_scale);
}

// Projects onto the plane z = 0 along the sun's direction (column-major for glMultMatrixd).
void ShadowMatrix(double m[16]) {
  const double lx = kSun.x(), ly = kSun.y(), lz = kSun.z();
  const double rows[4][4] = {{lz, 0, -lx, 0}, {0, lz, -ly, 0}, {0, 0, 0, 0}, {0, 0, 0, lz}};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m[c * 4 + r] = rows[r][c];
  }
}

}  // namespace

Renderer::Renderer(const std::string& font_path, int font_px) {
  quadric_ = gluNewQuadric();
  gluQuadricNormals(quadric_, GLU_SMOOTH);
  // Unit sphere and unit cylinder compiled once: GLU regenerates its vertices at every call.
  lists_ = glGenLists(2);
  glNewList(lists_, GL_COMPILE);
  gluSphere(quadric_, 1.0, kSlices, kSlices / 2);
  glEndList();
  glNewList(lists_ + 1, GL_COMPILE);
  gluCylinder(quadric_, 1.0, 1.0, 1.0, kSlices, 1);
  glEndList();
  text_ = std::make_unique<TextRenderer>(font_path, font_px);
  if (!text_->ok()) text_error_ = text_->error();
}

Renderer::~Renderer() {
  text_.reset();
  if (terrain_list_) glDeleteLists(terrain_list_, 1);
  if (lists_) glDeleteLists(lists_, 2);
  if (quadric_) gluDeleteQuadric(quadric_);
}

std::string Renderer::GlInfo() {
  auto s = [](GLenum e) {
    const GLubyte* v = glGetString(e);
    return v ? std::string(reinterpret_cast<const char*>(v)) : std::string("?");
  };
  return s(GL_VENDOR) + " / " + s(GL_RENDERER) + " / " + s(GL_VERSION);
}

void Renderer::Sphere(const Eigen::Vector3d& c, double radius) {
  glPushMatrix();
  glTranslated(c.x(), c.y(), c.z());
  glScaled(radius, radius, radius);
  glCallList(lists_);
  glPopMatrix();
}

void Renderer::Capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  const Eigen::Vector3d d = b - a;
  const double len = d.norm();
  Sphere(a, radius);
  Sphere(b, radius);
  if (len < 1e-9) return;
  glPushMatrix();
  glTranslated(a.x(), a.y(), a.z());
  // Turn +z (GLU's cylinder axis) onto d.
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(d);
  const double angle = std::acos(std::clamp(d.z() / len, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  if (axis.norm() > 1e-12) {
    glRotated(angle, axis.x(), axis.y(), axis.z());
  } else if (d.z() < 0) {
    glRotated(180, 1, 0, 0);
  }
  glScaled(radius, radius, len);
  glCallList(lists_ + 1);
  glPopMatrix();
}

void Renderer::SetTerrain(const Terrain& terrain) {
  terrain_ = terrain;
  if (terrain_list_) glDeleteLists(terrain_list_, 1);
  terrain_list_ = 0;
  const std::vector<TerrainTriangle> mesh = TerrainMesh(terrain);
  if (mesh.empty()) return;
  terrain_list_ = glGenLists(1);
  glNewList(terrain_list_, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  for (const TerrainTriangle& t : mesh) {
    SetColour(t.colour);
    glNormal3d(t.normal.x(), t.normal.y(), t.normal.z());
    for (const Eigen::Vector3d& v : t.vertex) glVertex3d(v.x(), v.y(), v.z());
  }
  glEnd();
  glEndList();
}

void Renderer::DrawTerrain() {
  if (!terrain_list_) return;
  // Drawn over the ground with a small depth offset: the rough patch's border lies on z = 0.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -1.0f);
  glCallList(terrain_list_);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::DrawBackground() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glBegin(GL_QUADS);
  glColor3fv(kSkyBottom);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glColor3fv(kSkyTop);
  glVertex2f(1, 1);
  glVertex2f(-1, 1);
  glEnd();
}

void Renderer::DrawGround(const Eigen::Vector3d& focus) {
  const double cx = std::round(focus.x()), cy = std::round(focus.y());
  const double half = 8.0;
  glPushMatrix();
  glMultMatrixd(GroundShear(terrain_).data());  // onto the slope, if any
  glDisable(GL_LIGHTING);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  glColor3f(0.80f, 0.80f, 0.77f);
  glBegin(GL_QUADS);
  glNormal3d(0, 0, 1);
  glVertex3d(cx - half, cy - half, 0);
  glVertex3d(cx + half, cy - half, 0);
  glVertex3d(cx + half, cy + half, 0);
  glVertex3d(cx - half, cy + half, 0);
  glEnd();
  glDisable(GL_POLYGON_OFFSET_FILL);

  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glLineWidth(1.0f);
  glBegin(GL_LINES);
  // 10 cm grid near the robot, 1 m grid out to the horizon.
  glColor4f(0.35f, 0.35f, 0.35f, 0.35f);
  const double fine = 2.0;
  for (int i = -20; i <= 20; ++i) {
    const double o = i * 0.1;
    glVertex3d(cx + o, cy - fine, 0);
    glVertex3d(cx + o, cy + fine, 0);
    glVertex3d(cx - fine, cy + o, 0);
    glVertex3d(cx + fine, cy + o, 0);
  }
  glColor4f(0.25f, 0.25f, 0.25f, 0.6f);
  for (int i = -8; i <= 8; ++i) {
    glVertex3d(cx + i, cy - half, 0);
    glVertex3d(cx + i, cy + half, 0);
    glVertex3d(cx - half, cy + i, 0);
    glVertex3d(cx + half, cy + i, 0);
  }
  glEnd();
  // World axes at the origin: x red, y green, 0.15 m.
  glLineWidth(3.0f);
  glBegin(GL_LINES);
  glColor3f(0.85f, 0.15f, 0.15f);
  glVertex3d(0, 0, 0.001);
  glVertex3d(0.15, 0, 0.001);
  glColor3f(0.15f, 0.65f, 0.15f);
  glVertex3d(0, 0, 0.001);
  glVertex3d(0, 0.15, 0.001);
  glEnd();
  glLineWidth(1.0f);
  glDisable(GL_BLEND);
  glPopMatrix();
}

void Renderer::DrawRobot(const RobotFigure& f, bool shadow) {
  // Body: the circular plate about the centre frame's z axis, and the red dot of Fig. 2 on
  // top towards leg 1.
  glPushMatrix();
  glMultMatrixd(f.body_pose.matrix().data());
  if (!shadow) SetColour(f.body_colour);
  glTranslated(0, 0, -f.body_thickness_m / 2);
  gluCylinder(quadric_, f.body_radius_m, f.body_radius_m, f.body_thickness_m, 48, 1);
  glPushMatrix();
  glRotated(180, 1, 0, 0);
  gluDisk(quadric_, 0, f.body_radius_m, 48, 1);
  glPopMatrix();
  glTranslated(0, 0, f.body_thickness_m);
  gluDisk(quadric_, 0, f.body_radius_m, 48, 1);
  if (!shadow && !f.ghost) {
    glColor4f(0.85f, 0.08f, 0.08f, 1.0f);
    glTranslated(0.75 * f.body_radius_m, 0, 0.001);
    gluDisk(quadric_, 0, 0.012, 24, 1);
  }
  glPopMatrix();

  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegPoints& p = f.legs[leg];
    // p: L, H, K, A, F1, F. L->H is the hip servo under the plate.
    if (!shadow) SetColour(f.joint_colour);
    Capsule(p[0], p[1], f.link_radius_m[0] * 1.2);
    if (!shadow) SetColour(f.leg_colour);
    Capsule(p[1], p[2], f.link_radius_m[0]);  // coxa, L3
    Capsule(p[2], p[3], f.link_radius_m[1]);  // femur, L4
    Capsule(p[3], p[4], f.link_radius_m[2]);  // tibia, L5
    Capsule(p[4], p[5], f.link_radius_m[2]);  // foot, L6
    if (!shadow) SetColour(f.joint_colour);
    Sphere(p[2], f.link_radius_m[0] * 1.35);  // knee servo
    Sphere(p[3], f.link_radius_m[1] * 1.35);  // ankle servo
    if (!shadow) {
      if (f.lifted[leg]) {
        glColor4f(1.0f, 0.85f, 0.2f, f.ghost ? f.body_colour.a : 1.0f);
      } else {
        SetColour(f.leg_colour);
      }
    }
    Sphere(p[5], f.foot_radius_m);
  }
}

void Renderer::DrawContacts(const std::vector<ContactMarker>& contacts) {
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (const ContactMarker& m : contacts) {
    glPushMatrix();
    glTranslated(m.foot.x(), m.foot.y(), TerrainHeight(terrain_, m.foot.x(), m.foot.y()) + 0.0015);
    if (m.contact) {
      glColor4f(0.10f, 0.75f, 0.25f, 0.85f);
      gluDisk(quadric_, 0.0, 0.022, 32, 1);
    } else {
      glColor4f(0.85f, 0.25f, 0.15f, 0.8f);
      gluDisk(quadric_, 0.016, 0.022, 32, 1);
    }
    glPopMatrix();
    if (m.contact && m.force_n.norm() > 1e-6) {
      // Contact force, 1 cm per newton.
      glLineWidth(2.5f);
      glColor4f(0.05f, 0.45f, 0.15f, 0.9f);
      glBegin(GL_LINES);
      glVertex3d(m.foot.x(), m.foot.y(), m.foot.z());
      const Eigen::Vector3d tip = m.foot + 0.01 * m.force_n;
      glVertex3d(tip.x(), tip.y(), tip.z());
      glEnd();
      glLineWidth(1.0f);
    }
  }
  glDisable(GL_BLEND);
}

void Renderer::DrawOverlay(const OverlayText& text, int width, int height) {
  if (!text_->ok()) return;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, height, 0, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const int lh = text_->line_height();
  auto panel = [&](const std::vector<OverlayLine>& lines, float y0) {
    if (lines.empty()) return;
    int w = 0;
    for (const OverlayLine& l : lines) w = std::max(w, text_->Width(l.text));
    glColor4f(0.08f, 0.10f, 0.13f, 0.62f);
    glBegin(GL_QUADS);
    glVertex2f(6, y0 - 4);
    glVertex2f(18 + w, y0 - 4);
    glVertex2f(18 + w, y0 + lh * lines.size() + 4);
    glVertex2f(6, y0 + lh * lines.size() + 4);
    glEnd();
    float y = y0;
    for (const OverlayLine& l : lines) {
      text_->Draw(l.text, 12, y, l.colour.r, l.colour.g, l.colour.b, l.colour.a);
      y += lh;
    }
  };
  panel(text.top, 10);
  panel(text.bottom, height - 10 - lh * static_cast<float>(text.bottom.size()));
  glDisable(GL_BLEND);
  text_->EndFrame();
}

void Renderer::Draw(const Scene& scene, const OrbitCamera& camera, const OverlayText& text,
                    int width, int height) {
  glViewport(0, 0, width, height);
  glClearColor(kSkyBottom[0], kSkyBottom[1], kSkyBottom[2], 1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  DrawBackground();

  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(camera.ProjectionMatrix(static_cast<double>(width) / std::max(1, height)).data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(camera.ViewMatrix().data());

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  // Distance fog blends the ground into the sky instead of a hard edge.
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, static_cast<float>(camera.distance() + 1.5));
  glFogf(GL_FOG_END, static_cast<float>(camera.distance() + 7.0));
  glFogfv(GL_FOG_COLOR, kSkyBottom);
  if (terrain_.rough) {
    // The ground has a hole where the rough patch is (its dips go below z = 0): mark the
    // patch's rectangle in the stencil and draw the ground grid only outside it.
    const Heightfield& h = terrain_.rough_ground;
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glBegin(GL_QUADS);
    glVertex3d(h.x0, h.y0, 0);
    glVertex3d(h.x1(), h.y0, 0);
    glVertex3d(h.x1(), h.y1(), 0);
    glVertex3d(h.x0, h.y1(), 0);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  }
  DrawGround(scene.focus);
  glDisable(GL_STENCIL_TEST);

  // Planar shadows of the solid robots, each pixel darkened once (stencil).
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glDisable(GL_DEPTH_TEST);
  glColor4f(0.0f, 0.0f, 0.0f, 0.22f);
  for (const RobotFigure& f : scene.robots) {
    if (f.ghost) continue;
    glPushMatrix();
    double m[16];
    ShadowMatrix(m);
    glMultMatrixd(m);
    DrawRobot(f, /*shadow=*/true);
    glPopMatrix();
  }
  glDisable(GL_STENCIL_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);

  DrawContacts(scene.contacts);

  // Lit robots: the sun and a sky fill light.
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat sun[4] = {static_cast<float>(kSun.x()), static_cast<float>(kSun.y()),
                          static_cast<float>(kSun.z()), 0.0f};
  const GLfloat diffuse[4] = {0.75f, 0.75f, 0.72f, 1.0f};
  const GLfloat ambient[4] = {0.38f, 0.40f, 0.44f, 1.0f};
  const GLfloat specular[4] = {0.25f, 0.25f, 0.25f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, sun);  // in world coordinates: view matrix is loaded
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
  DrawTerrain();
  for (const RobotFigure& f : scene.robots) {
    if (!f.ghost) DrawRobot(f, false);
  }
  // Ghosts: translucent, without writing depth, so the real robot shows through.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  for (const RobotFigure& f : scene.robots) {
    if (f.ghost) DrawRobot(f, false);
  }
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);

  DrawOverlay(text, width, height);
}

Image Renderer::RenderToImage(const Scene& scene, const OrbitCamera& camera,
                              const OverlayText& text, int width, int height) {
  if (width <= 0 || height <= 0) throw std::runtime_error("screenshot size must be positive");
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const GLsizei samples = std::min<GLint>(4, max_samples);

  // A multisampled framebuffer to draw in, a plain one to resolve into and read back.
  GLuint fbo[2] = {0, 0}, rb[3] = {0, 0, 0};
  glGenFramebuffers(2, fbo);
  glGenRenderbuffers(3, rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  const GLenum draw_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[2]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[2]);
  const GLenum read_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);

  Image image(width, height);
  const bool ok = draw_status == GL_FRAMEBUFFER_COMPLETE && read_status == GL_FRAMEBUFFER_COMPLETE;
  if (ok) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
    Draw(scene, camera, text, width, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[1]);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, image.rgb.data());
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(2, fbo);
  glDeleteRenderbuffers(3, rb);
  if (!ok) {
    throw std::runtime_error("off-screen framebuffer incomplete (status 0x" +
                             std::to_string(draw_status) + "/" + std::to_string(read_status) +
                             "); " + GlInfo());
  }
  FlipRows(&image);
  return image;
}

}  // namespace hexapod::viewer
