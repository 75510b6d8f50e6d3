// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers

// A small software renderer for the ridge_valley_3 tool: point clouds drawn as depth-tested screen-space discs
// ("splats") with optional Lambert shading, polylines drawn over them, written as PNG with libpng. No GUI, no
// CGAL: the tool's pictures must be produced on headless machines.
//
// Camera convention (orthographic): the camera looks at the centre of a bounding box from the direction
//   toward = (cos(elevation) cos(azimuth), cos(elevation) sin(azimuth), sin(elevation)),
// so azimuth 0 puts the camera on the +x side, azimuth 90 on the +y side, elevation 90 straight above. The screen
// "right" axis is horizontal, (-sin(azimuth), cos(azimuth), 0), and world z always points up on the screen (for
// elevation 90 "up" is -(cos(azimuth), sin(azimuth), 0)). Depth grows toward the camera.

#ifndef RV3_TOOL_PNG_RENDERER_H
#define RV3_TOOL_PNG_RENDERER_H

#include <rv3_tool/color_maps.h>

#include <png.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace rv3_tool {

typedef std::array<double, 3> Vec3;

/// An orthographic camera looking at the centre of a bounding box.
struct View {
  double azimuth_deg = 30.;   ///< rotation about the world z axis, in degrees (0: camera on the +x side)
  double elevation_deg = 35.; ///< angle above the xy plane, in degrees (90: looking straight down -z)
  int width = 1200, height = 900;
  Rgb background{255, 255, 255};
};

/// The scene extent framed by a view; share one box between pictures to share one camera.
struct Bounding_box { Vec3 min, max; };

/// returns the box of the finite points of `points` (the unit cube at the origin if there is none).
inline Bounding_box bounding_box(const std::vector<Vec3>& points)
{
  const double inf = std::numeric_limits<double>::infinity();
  Bounding_box b{Vec3{inf, inf, inf}, Vec3{-inf, -inf, -inf}};
  bool any = false;
  for (const Vec3& p : points) {
    if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))) continue;
    any = true;
    for (int i = 0; i < 3; ++i) {
      b.min[i] = std::min(b.min[i], p[i]);
      b.max[i] = std::max(b.max[i], p[i]);
    }
  }
  if (!any) return Bounding_box{Vec3{0., 0., 0.}, Vec3{1., 1., 1.}};
  return b;
}

/// returns the smallest box containing `a` and `b` (e.g. a cloud before and after enhancement).
inline Bounding_box united(const Bounding_box& a, const Bounding_box& b)
{
  Bounding_box u;
  for (int i = 0; i < 3; ++i) {
    u.min[i] = std::min(a.min[i], b.min[i]);
    u.max[i] = std::max(a.max[i], b.max[i]);
  }
  return u;
}

/// An 8-bit RGB raster, row 0 at the top.
class Image {
public:
  Image() : Image(0, 0, Rgb{255, 255, 255}) {}
  Image(int w, int h, Rgb background)
    : w_(std::max(w, 0)), h_(std::max(h, 0)), background_(background),
      pixels_(std::size_t(std::max(w, 0)) * std::size_t(std::max(h, 0)), background)
  {}

  int width() const { return w_; }
  int height() const { return h_; }
  Rgb background() const { return background_; }

  /// returns the pixel at column `x`, row `y`; the background outside the image.
  Rgb pixel(int x, int y) const { return inside(x, y) ? pixels_[index(x, y)] : background_; }
  /// sets the pixel at column `x`, row `y`; ignored outside the image.
  void set_pixel(int x, int y, Rgb c)
  {
    if (inside(x, y)) pixels_[index(x, y)] = c;
  }

  /// writes the image as an 8-bit RGB PNG to `file` (overwriting it); on failure returns `false` and sets `error`.
  bool write_png(const std::string& file, std::string& error) const
  {
    if (w_ <= 0 || h_ <= 0) {
      error = "cannot write an empty image to '" + file + "'";
      return false;
    }
    std::FILE* f = std::fopen(file.c_str(), "wb");
    if (f == nullptr) {
      error = "cannot open '" + file + "' for writing: " + std::strerror(errno);
      return false;
    }
    std::vector<unsigned char> bytes(pixels_.size() * 3);
    for (std::size_t i = 0; i < pixels_.size(); ++i) {
      bytes[3 * i] = pixels_[i].r;
      bytes[3 * i + 1] = pixels_[i].g;
      bytes[3 * i + 2] = pixels_[i].b;
    }
    png_image img;
    std::memset(&img, 0, sizeof(img));
    img.version = PNG_IMAGE_VERSION;
    img.width = png_uint_32(w_);
    img.height = png_uint_32(h_);
    img.format = PNG_FORMAT_RGB;
    const bool ok = png_image_write_to_stdio(&img, f, 0, bytes.data(), png_int_32(3 * w_), nullptr) != 0;
    if (!ok) error = "cannot write PNG '" + file + "': " + img.message;
    png_image_free(&img);
    // A full disk shows up only when the buffered data is flushed.
    const bool closed = std::fclose(f) == 0;
    if (ok && !closed) error = "cannot write PNG '" + file + "': " + std::strerror(errno);
    return ok && closed;
  }

private:
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < w_ && y < h_; }
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(w_) + std::size_t(x); }

  int w_, h_;
  Rgb background_;
  std::vector<Rgb> pixels_;
};

/// reads a PNG file (any colour type, converted to 8-bit RGB; alpha composited on white) into `out`.
inline bool read_png(const std::string& file, Image& out, std::string& error)
{
  png_image img;
  std::memset(&img, 0, sizeof(img));
  img.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&img, file.c_str()) == 0) {
    error = "cannot read PNG '" + file + "': " + img.message;
    png_image_free(&img);
    return false;
  }
  img.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> bytes(PNG_IMAGE_SIZE(img));
  png_color white;
  white.red = white.green = white.blue = 255;
  if (png_image_finish_read(&img, &white, bytes.data(), 0, nullptr) == 0) {
    error = "cannot decode PNG '" + file + "': " + img.message;
    png_image_free(&img);
    return false;
  }
  const int w = int(img.width), h = int(img.height);
  out = Image(w, h, Rgb{255, 255, 255});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = &bytes[3 * (std::size_t(y) * std::size_t(w) + std::size_t(x))];
      out.set_pixel(x, y, Rgb{p[0], p[1], p[2]});
    }
  png_image_free(&img);
  return true;
}

/// returns `left` and `right` next to each other, `gap_px` apart, vertically centred, on `left`'s background.
inline Image side_by_side(const Image& left, const Image& right, int gap_px = 8)
{
  const int gap = std::max(gap_px, 0);
  const int h = std::max(left.height(), right.height());
  Image out(left.width() + gap + right.width(), h, left.background());
  const int yl = (h - left.height()) / 2, yr = (h - right.height()) / 2;
  for (int y = 0; y < left.height(); ++y)
    for (int x = 0; x < left.width(); ++x) out.set_pixel(x, y + yl, left.pixel(x, y));
  for (int y = 0; y < right.height(); ++y)
    for (int x = 0; x < right.width(); ++x) out.set_pixel(left.width() + gap + x, y + yr, right.pixel(x, y));
  return out;
}

/// Draws point clouds and polylines into an `Image` from a `View` framing a `Bounding_box`.
/// Draw the points first, then the polylines (lines are tested against the splats' depth, not the reverse).
class Renderer {
public:
  /// Fraction of the image width/height left empty on each side of the projected box.
  static constexpr double margin_fraction = 0.04;
  /// Shading: intensity = ambient + (1 - ambient) |n.l| with the light at the camera.
  static constexpr double ambient = 0.3;
  /// Largest splat radius in pixels (keeps sparse clouds fast to draw; they then show gaps).
  static constexpr double max_splat_radius_px = 12.;

  /// fits the projection of `scene`'s eight corners, with `margin_fraction`, into the image of `view`.
  Renderer(const View& view, const Bounding_box& scene)
    : view_(view), image_(view.width, view.height, view.background),
      splat_depth_(pixel_count(), -std::numeric_limits<float>::infinity()), splat_slope_(pixel_count(), 0.f),
      line_depth_(pixel_count(), -std::numeric_limits<float>::infinity()),
      coverage_(pixel_count(), 0.f), coverage_depth_(pixel_count(), 0.f)
  {
    const double pi = 3.14159265358979323846;
    const double a = view.azimuth_deg * pi / 180., e = view.elevation_deg * pi / 180.;
    toward_ = Vec3{std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
    right_ = Vec3{-std::sin(a), std::cos(a), 0.};
    up_ = Vec3{-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e)};
    double extent_x = 0., extent_y = 0., diagonal2 = 0.;
    for (int i = 0; i < 3; ++i) {
      const double s = std::isfinite(scene.max[i] - scene.min[i]) ? std::max(scene.max[i] - scene.min[i], 0.) : 0.;
      center_[i] = std::isfinite(scene.max[i] + scene.min[i]) ? 0.5 * (scene.max[i] + scene.min[i]) : 0.;
      // The projection of a box is centrally symmetric: its extent along a screen axis is sum |axis_i| size_i.
      extent_x += std::abs(right_[i]) * s;
      extent_y += std::abs(up_[i]) * s;
      diagonal2 += s * s;
    }
    const double usable_w = std::max(1., view.width * (1. - 2. * margin_fraction));
    const double usable_h = std::max(1., view.height * (1. - 2. * margin_fraction));
    const double tiny = 1e-12 * std::max(1., std::sqrt(diagonal2));
    if (extent_x > tiny && extent_y > tiny)
      scale_ = std::min(usable_w / extent_x, usable_h / extent_y);
    else if (extent_x > tiny)
      scale_ = usable_w / extent_x;
    else if (extent_y > tiny)
      scale_ = usable_h / extent_y;
    else
      scale_ = std::min(usable_w, usable_h) / std::max(std::sqrt(diagonal2), 1.);
  }

  /// returns the number of pixels per world unit.
  double pixels_per_unit() const { return scale_; }
  const Vec3& toward_camera() const { return toward_; }
  const Vec3& screen_right() const { return right_; }
  const Vec3& screen_up() const { return up_; }

  /// projects `p` to continuous pixel coordinates (pixel (i, j) covers [i, i+1) x [j, j+1), row 0 at the top)
  /// and depth (world units, growing toward the camera, 0 at the box centre).
  void project(const Vec3& p, double& sx, double& sy, double& depth) const
  {
    const Vec3 q{p[0] - center_[0], p[1] - center_[1], p[2] - center_[2]};
    sx = 0.5 * view_.width + dot(q, right_) * scale_;
    sy = 0.5 * view_.height - dot(q, up_) * scale_;
    depth = dot(q, toward_);
  }

  /// returns the shading factor in [ambient, 1] for normal `n` (any length, any orientation; 1 for a null normal).
  double shading(const Vec3& n) const
  {
    const double len = std::sqrt(dot(n, n));
    if (!(len > 0.) || !std::isfinite(len)) return 1.;
    return ambient + (1. - ambient) * std::min(1., std::abs(dot(n, toward_)) / len);
  }

  /// draws one disc per point, of radius `splat_radius` (world units; converted to pixels and clamped to
  /// [1, max_splat_radius_px]), depth-tested. `colors` has one entry per point, or one for all, or none (light
  /// grey). If `normals` is not empty (one per point, unoriented is fine), colours are shaded (see `shading()`)
  /// and each disc's depth follows the point's tangent plane, so that overlapping splats of one surface meet
  /// along their intersection rather than by drawing order. Non-finite points are skipped.
  void draw_points(const std::vector<Vec3>& positions, const std::vector<Vec3>& normals,
                   const std::vector<Rgb>& colors, double splat_radius)
  {
    if (!normals.empty() && normals.size() != positions.size())
      throw std::invalid_argument("Renderer::draw_points(): normals and positions differ in size");
    if (colors.size() > 1 && colors.size() != positions.size())
      throw std::invalid_argument("Renderer::draw_points(): colors and positions differ in size");
    const double radius_world = std::isfinite(splat_radius) ? std::max(splat_radius, 0.) : 0.;
    const double rp = std::clamp(radius_world * scale_, 1., max_splat_radius_px);
    max_splat_radius_world_ = std::max(max_splat_radius_world_, rp / scale_);
    const double rp2 = rp * rp;
    const int W = view_.width, H = view_.height;
    if (W <= 0 || H <= 0) return;
    int rx0 = W, ry0 = H, rx1 = -1, ry1 = -1; // pixels touched by this call
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const Vec3& p = positions[i];
      if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))) continue;
      double sx, sy, z;
      project(p, sx, sy, z);
      if (!(sx > -rp - 1. && sy > -rp - 1. && sx < W + rp + 1. && sy < H + rp + 1.)) continue; // off screen
      const Rgb base = colors.empty() ? Rgb{200, 200, 200} : colors[colors.size() == 1 ? 0 : i];
      double s = 1., gx = 0., gy = 0., slope = 2.; // a flat disc: the surface's slope is unknown
      if (!normals.empty()) {
        const Vec3& n = normals[i];
        s = shading(n);
        const double len = std::sqrt(dot(n, n));
        if (len > 0. && std::isfinite(len)) {
          const double nr = dot(n, right_) / len, nu = dot(n, up_) / len;
          double nd = dot(n, toward_) / len;
          // At the silhouette the tangent plane contains the view direction: cap its slope at 10.
          if (std::abs(nd) < 0.1) nd = nd < 0. ? -0.1 : 0.1;
          gx = -nr / (nd * scale_);
          gy = nu / (nd * scale_); // screen rows grow downward while `up` grows upward
          slope = std::sqrt(nr * nr + nu * nu) / std::abs(nd);
        }
      }
      const Rgb c{shade_channel(base.r, s), shade_channel(base.g, s), shade_channel(base.b, s)};
      const int x0 = std::max(0, int(std::ceil(sx - rp - 0.5))), x1 = std::min(W - 1, int(std::floor(sx + rp - 0.5)));
      const int y0 = std::max(0, int(std::ceil(sy - rp - 0.5))), y1 = std::min(H - 1, int(std::floor(sy + rp - 0.5)));
      rx0 = std::min(rx0, x0);
      rx1 = std::max(rx1, x1);
      ry0 = std::min(ry0, y0);
      ry1 = std::max(ry1, y1);
      for (int y = y0; y <= y1; ++y) {
        const double dy = y + 0.5 - sy;
        for (int x = x0; x <= x1; ++x) {
          const double dx = x + 0.5 - sx;
          if (dx * dx + dy * dy > rp2) continue;
          const std::size_t k = std::size_t(y) * std::size_t(W) + std::size_t(x);
          const float d = float(z + gx * dx + gy * dy);
          if (d > splat_depth_[k]) {
            splat_depth_[k] = d;
            splat_slope_[k] = float(slope);
            image_.set_pixel(x, y, c);
          }
        }
      }
    }
    // A second pass closes what the first one narrowed (larger gaps of irregular sampling).
    if (hole_filling_ && rx1 >= rx0 && ry1 >= ry0)
      for (int pass = 0; pass < 2; ++pass)
        if (fill_holes(rx0, ry0, rx1, ry1, std::clamp(int(std::ceil(2. * rp)) + 1, 2, 16), 2. * rp / scale_) == 0)
          break;
  }

  /// enables (the default) or disables the hole filling done at the end of each `draw_points()`: a pixel that
  /// shows the background, or a surface much farther than its surroundings, is given the colour and depth of its
  /// nearest neighbour when splats nearer to the camera surround it, on both sides along at least three of the
  /// four pixel axes and diagonals, within about one splat radius. It closes the gaps that irregular sampling
  /// leaves between splats without growing the silhouette.
  void set_hole_filling(bool on) { hole_filling_ = on; }

  /// sets the distance `b` (world units) by which a line may lie behind a splat facing the camera and still be
  /// drawn; behind a splat whose tangent plane has depth slope `s` the tolerance is `b (1 + s)`, since a disc misses
  /// the surface by about its radius times the slope (`s = 2` for splats drawn without normals). A negative value
  /// restores the default: the larger of the biggest splat radius drawn so far and 2 pixels.
  void set_line_depth_bias(double b) { line_depth_bias_ = b; }
  double line_depth_bias() const
  {
    if (line_depth_bias_ >= 0.) return line_depth_bias_;
    return std::max(max_splat_radius_world_, 2. / scale_);
  }

  /// draws the polyline through `vertices` (a non-finite vertex breaks it) with round joints, `width_px` wide,
  /// antialiased, unshaded. A pixel is drawn where the line is at most `line_depth_bias()` behind the splats
  /// (so a line on the surface shows, a line behind the object does not) and not behind a line drawn before.
  void draw_polyline(const std::vector<Vec3>& vertices, Rgb color, double width_px = 3.)
  {
    if (view_.width <= 0 || view_.height <= 0) return;
    const double hw = 0.5 * (std::isfinite(width_px) ? std::max(width_px, 0.5) : 3.);
    const double bias = line_depth_bias();
    touched_.clear();
    for (std::size_t i = 0; i + 1 < vertices.size(); ++i) {
      const Vec3 &a = vertices[i], &b = vertices[i + 1];
      if (!(finite(a) && finite(b))) continue;
      double ax, ay, az, bx, by, bz;
      project(a, ax, ay, az);
      project(b, bx, by, bz);
      rasterize_segment(ax, ay, az, bx, by, bz, hw, bias);
    }
    if (vertices.size() == 1 && finite(vertices[0])) {
      double ax, ay, az;
      project(vertices[0], ax, ay, az);
      rasterize_segment(ax, ay, az, ax, ay, az, hw, bias);
    }
    // Blend once per pixel, with the best coverage over all segments, so that joints are not darker.
    const int W = view_.width;
    for (std::size_t k : touched_) {
      const int x = int(k % std::size_t(W)), y = int(k / std::size_t(W));
      const double c = coverage_[k];
      const Rgb o = image_.pixel(x, y);
      image_.set_pixel(x, y, Rgb{blend(o.r, color.r, c), blend(o.g, color.g, c), blend(o.b, color.b, c)});
      line_depth_[k] = std::max(line_depth_[k], coverage_depth_[k]);
      coverage_[k] = 0.f;
    }
    touched_.clear();
  }

  const Image& image() const { return image_; }

private:
  static double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  // Clamps before converting: a far-away vertex must not overflow `int`.
  static int to_pixel(double v, int n) { return int(std::clamp(v, 0., double(std::max(n - 1, 0)))); }
  static bool finite(const Vec3& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }
  static unsigned char shade_channel(unsigned char v, double s)
  {
    return static_cast<unsigned char>(std::clamp(std::lround(double(v) * s), 0L, 255L));
  }
  static unsigned char blend(unsigned char under, unsigned char over, double c)
  {
    return static_cast<unsigned char>(std::clamp(std::lround(under + (double(over) - under) * c), 0L, 255L));
  }
  std::size_t pixel_count() const
  {
    return std::size_t(std::max(view_.width, 0)) * std::size_t(std::max(view_.height, 0));
  }

  // Reads a snapshot so that filled pixels do not propagate into larger holes; `tau` (world units, per unit of
  // slope of the surrounding splat) separates a surface seen through a gap from the same surface's own relief.
  std::size_t fill_holes(int x0, int y0, int x1, int y1, int reach, double tau)
  {
    std::size_t filled = 0;
    const int W = view_.width, H = view_.height;
    const int X0 = std::max(0, x0 - reach), Y0 = std::max(0, y0 - reach);
    const int X1 = std::min(W - 1, x1 + reach), Y1 = std::min(H - 1, y1 + reach);
    const int sw = X1 - X0 + 1, sh = Y1 - Y0 + 1;
    std::vector<float> depth(std::size_t(sw) * std::size_t(sh)), slope(depth.size());
    for (int y = 0; y < sh; ++y)
      for (int x = 0; x < sw; ++x) {
        const std::size_t k = std::size_t(Y0 + y) * std::size_t(W) + std::size_t(X0 + x);
        depth[std::size_t(y) * std::size_t(sw) + std::size_t(x)] = splat_depth_[k];
        slope[std::size_t(y) * std::size_t(sw) + std::size_t(x)] = splat_slope_[k];
      }
    const Image before = image_;
    static const int axes[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float d = depth[std::size_t(y - Y0) * std::size_t(sw) + std::size_t(x - X0)];
        int enclosed = 0, best_dist = std::numeric_limits<int>::max(), bx = -1, by = -1;
        for (int a = 0; a < 4 && enclosed + (4 - a) >= 3; ++a) {
          bool both = true;
          for (int side = -1; side <= 1 && both; side += 2) {
            bool found = false;
            for (int step = 1; step <= reach && !found; ++step) {
              const int qx = x + side * step * axes[a][0], qy = y + side * step * axes[a][1];
              if (qx < X0 || qy < Y0 || qx > X1 || qy > Y1) break;
              const std::size_t q = std::size_t(qy - Y0) * std::size_t(sw) + std::size_t(qx - X0);
              if (depth[q] > d + tau * (1. + slope[q])) {
                found = true;
                const int dist = step * step * (a < 2 ? 1 : 2);
                if (dist < best_dist) {
                  best_dist = dist;
                  bx = qx;
                  by = qy;
                }
              }
            }
            both = found;
          }
          if (both) ++enclosed;
        }
        if (enclosed < 3) continue;
        const std::size_t k = std::size_t(y) * std::size_t(W) + std::size_t(x);
        splat_depth_[k] = depth[std::size_t(by - Y0) * std::size_t(sw) + std::size_t(bx - X0)];
        splat_slope_[k] = slope[std::size_t(by - Y0) * std::size_t(sw) + std::size_t(bx - X0)];
        image_.set_pixel(x, y, before.pixel(bx, by));
        ++filled;
      }
    return filled;
  }

  // Coverage is 1 within `hw` of the segment and falls to 0 over one pixel, the cheap antialiasing of a capsule.
  void rasterize_segment(double ax, double ay, double az, double bx, double by, double bz, double hw, double bias)
  {
    const int W = view_.width, H = view_.height;
    const double reach = hw + 0.5;
    const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy, len = std::sqrt(len2);
    const int y0 = to_pixel(std::floor(std::min(ay, by) - reach), H), y1 = to_pixel(std::ceil(std::max(ay, by) + reach), H);
    const double bx0 = std::min(ax, bx) - reach, bx1 = std::max(ax, bx) + reach;
    for (int y = y0; y <= y1; ++y) {
      const double py = y + 0.5;
      // Limit the row to where the distance to the infinite line is within reach: long diagonal segments stay cheap.
      double lo = bx0, hi = bx1;
      if (len > 0. && std::abs(dy) > 1e-9 * len) {
        const double xc = ax + (py - ay) * dx / dy, half = (reach + 1.) * len / std::abs(dy);
        lo = std::max(lo, xc - half);
        hi = std::min(hi, xc + half);
      }
      if (!(lo <= hi)) continue;
      const int x0 = to_pixel(std::floor(lo), W), x1 = to_pixel(std::ceil(hi), W);
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5;
        double t = len2 > 0. ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.;
        t = std::clamp(t, 0., 1.);
        const double cx = ax + t * dx - px, cy = ay + t * dy - py;
        const double c = std::clamp(reach - std::sqrt(cx * cx + cy * cy), 0., 1.);
        if (c <= 0.) continue;
        const std::size_t k = std::size_t(y) * std::size_t(W) + std::size_t(x);
        const double depth = az + t * (bz - az);
        if (depth + bias * (1. + splat_slope_[k]) < splat_depth_[k] || depth < line_depth_[k]) continue;
        if (coverage_[k] == 0.f) touched_.push_back(k);
        if (float(c) > coverage_[k]) {
          coverage_[k] = float(c);
          coverage_depth_[k] = float(depth);
        }
      }
    }
  }

  View view_;
  Image image_;
  Vec3 center_{0., 0., 0.}, toward_{0., 0., 1.}, right_{1., 0., 0.}, up_{0., 1., 0.};
  double scale_ = 1.;
  double max_splat_radius_world_ = 0.;
  double line_depth_bias_ = -1.;
  bool hole_filling_ = true;
  std::vector<float> splat_depth_, splat_slope_, line_depth_, coverage_, coverage_depth_;
  std::vector<std::size_t> touched_;
};

} // namespace rv3_tool

#endif // RV3_TOOL_PNG_RENDERER_H
