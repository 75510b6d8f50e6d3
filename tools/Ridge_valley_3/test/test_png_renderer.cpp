// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers

// Tests of the tool's point-splatting renderer and colour maps against predictions made independently of the
// renderer's code (projected rectangles, Lambert's law, visibility on a sphere, PNG round trips), and the
// splat size of the pictures against the geometry of a grid and of scan lines.
//
// Usage: test_png_renderer [picture_directory]
// With a directory, also renders demonstration pictures there (sine surface, sphere, enhancement before/after).

#include <rv3_tool/color_maps.h>
#include <rv3_tool/png_renderer.h>
#include <rv3_tool/splat_spacing.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#define CHECK(cond)                                                                     \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::cerr << __FILE__ << ":" << __LINE__ << ": CHECK failed: " #cond << std::endl; \
      return false;                                                                     \
    }                                                                                   \
  } while (false)

#define CHECK_MSG(cond, msg)                                                            \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::cerr << __FILE__ << ":" << __LINE__ << ": CHECK failed: " #cond << " ("      \
                << msg << ")" << std::endl;                                             \
      return false;                                                                     \
    }                                                                                   \
  } while (false)

using rv3_tool::Bounding_box;
using rv3_tool::Image;
using rv3_tool::Renderer;
using rv3_tool::Rgb;
using rv3_tool::Vec3;
using rv3_tool::View;

namespace {

const double pi = 3.14159265358979323846;

std::string rgb_string(Rgb c)
{
  return "(" + std::to_string(int(c.r)) + "," + std::to_string(int(c.g)) + "," + std::to_string(int(c.b)) + ")";
}

// Rec. 709 luma on the encoded values, and relative luminance on linearised sRGB.
double luma(Rgb c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }
double linear(unsigned char v)
{
  const double s = v / 255.;
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}
double luminance(Rgb c) { return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b); }

// Mean distance to the k nearest neighbours averaged over points, as CGAL::compute_average_spacing (brute force).
double average_spacing(const std::vector<Vec3>& p, std::size_t k = 6)
{
  double sum = 0.;
  std::vector<double> d(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < p.size(); ++j) {
      const double a = p[i][0] - p[j][0], b = p[i][1] - p[j][1], c = p[i][2] - p[j][2];
      d[j] = a * a + b * b + c * c;
    }
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(k), d.end());
    std::sort(d.begin(), d.begin() + std::ptrdiff_t(k) + 1);
    double s = 0.;
    for (std::size_t j = 1; j <= k; ++j) s += std::sqrt(d[j]);
    sum += s / double(k);
  }
  return sum / double(p.size());
}

// A regular grid on [x0, x1] x [y0, y1] at height z.
std::vector<Vec3> grid_plane(double x0, double x1, double y0, double y1, double z, int nx, int ny)
{
  std::vector<Vec3> p;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      p.push_back(Vec3{x0 + (x1 - x0) * i / (nx - 1), y0 + (y1 - y0) * j / (ny - 1), z});
  return p;
}

// Points on a sphere (Fibonacci lattice: near-uniform) with their normals.
void fibonacci_sphere(std::size_t n, double radius, std::vector<Vec3>& p, std::vector<Vec3>& nrm)
{
  const double golden = pi * (3. - std::sqrt(5.));
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1. - 2. * (double(i) + 0.5) / double(n), r = std::sqrt(1. - z * z), a = golden * double(i);
    const Vec3 u{r * std::cos(a), r * std::sin(a), z};
    nrm.push_back(u);
    p.push_back(Vec3{radius * u[0], radius * u[1], radius * u[2]});
  }
}

bool test_camera_convention()
{
  const Bounding_box box{Vec3{-1., -1., -1.}, Vec3{1., 1., 1.}};
  double x0, y0, z0, x, y, z;
  {
    View v;
    v.azimuth_deg = 0.;
    v.elevation_deg = 0.; // camera on +x, looking toward -x: +y to the right, +z up
    const Renderer r(v, box);
    r.project(Vec3{0., 0., 0.}, x0, y0, z0);
    CHECK(std::abs(x0 - v.width / 2.) < 1e-9 && std::abs(y0 - v.height / 2.) < 1e-9 && std::abs(z0) < 1e-12);
    r.project(Vec3{0., 1., 0.}, x, y, z);
    CHECK(x > x0 + 1. && std::abs(y - y0) < 1e-9);
    r.project(Vec3{0., 0., 1.}, x, y, z);
    CHECK(y < y0 - 1. && std::abs(x - x0) < 1e-9);
    r.project(Vec3{1., 0., 0.}, x, y, z);
    CHECK(z > 0.99 && std::abs(x - x0) < 1e-9 && std::abs(y - y0) < 1e-9);
  }
  {
    View v;
    v.azimuth_deg = 90.;
    v.elevation_deg = 0.; // camera on +y: -x to the right
    const Renderer r(v, box);
    r.project(Vec3{0., 1., 0.}, x, y, z);
    CHECK(z > 0.99);
    r.project(Vec3{-1., 0., 0.}, x, y, z);
    CHECK(x > v.width / 2. + 1.);
  }
  {
    View v;
    v.azimuth_deg = -90.;
    v.elevation_deg = 90.; // from above, +x right and +y up on screen
    const Renderer r(v, box);
    r.project(Vec3{1., 0., 0.}, x, y, z);
    CHECK(x > v.width / 2. + 1. && std::abs(y - v.height / 2.) < 1e-6);
    r.project(Vec3{0., 1., 0.}, x, y, z);
    CHECK(y < v.height / 2. - 1. && std::abs(x - v.width / 2.) < 1e-6);
    r.project(Vec3{0., 0., 1.}, x, y, z);
    CHECK(z > 0.99);
  }
  {
    // Default view: world z up on screen, and a point on the +x+y side of the box is in front.
    const View v;
    const Renderer r(v, box);
    r.project(Vec3{0., 0., 0.}, x0, y0, z0);
    r.project(Vec3{0., 0., 1.}, x, y, z);
    CHECK(y < y0 - 1. && std::abs(x - x0) < 1e-9);
    r.project(Vec3{1., 1., 0.}, x, y, z);
    CHECK(z > 0.);
  }
  std::cout << "camera convention: OK" << std::endl;
  return true;
}

// A grid plane seen from above fills the rectangle predicted from the fitting rule and nothing else.
bool test_plane_fills_rectangle()
{
  View v;
  v.azimuth_deg = -90.;
  v.elevation_deg = 90.;
  v.width = 400;
  v.height = 300;
  const std::vector<Vec3> pts = grid_plane(0., 2., 0., 1., 0., 181, 91); // spacing h = 1/90
  const Bounding_box box = rv3_tool::bounding_box(pts);
  CHECK(box.min[0] == 0. && box.max[0] == 2. && box.max[1] == 1. && box.min[2] == 0. && box.max[2] == 0.);
  const double h = 1. / 90.;
  // Prediction: 2 x 1 units fit in 400 x 300 minus 4% on each side: min(368 / 2, 276 / 1) = 184 px per unit.
  const double scale = 184., x_lo = 200. - 184., x_hi = 200. + 184., y_lo = 150. - 92., y_hi = 150. + 92.;
  for (int shaded = 0; shaded < 2; ++shaded) {
    Renderer r(v, box);
    CHECK(std::abs(r.pixels_per_unit() - scale) < 1e-9);
    const std::vector<Vec3> normals = shaded ? std::vector<Vec3>(pts.size(), Vec3{0., 0., -1.}) : std::vector<Vec3>();
    r.draw_points(pts, normals, {Rgb{200, 60, 60}}, 0.75 * h); // 1.53 px, over the h / sqrt(2) = 1.45 px needed
    const Image& im = r.image();
    std::size_t inside = 0, covered = 0, stray = 0;
    for (int y = 0; y < im.height(); ++y)
      for (int x = 0; x < im.width(); ++x) {
        const bool bg = im.pixel(x, y) == v.background;
        if (x >= x_lo && x + 1 <= x_hi && y >= y_lo && y + 1 <= y_hi) {
          ++inside;
          if (!bg) ++covered;
        } else if (x + 1 < x_lo - 2 || x > x_hi + 2 || y + 1 < y_lo - 2 || y > y_hi + 2) {
          if (!bg) ++stray;
        }
      }
    CHECK_MSG(inside == 368u * 184u, inside);
    CHECK_MSG(double(covered) >= 0.98 * double(inside), covered << " of " << inside);
    CHECK_MSG(stray == 0, stray);
  }
  std::cout << "plane fills the predicted rectangle: OK" << std::endl;
  return true;
}

// Uniformly random samples leave gaps between splats of 0.7 x the average spacing; hole filling closes them
// without growing the silhouette, and leaves real holes (larger than a splat) open.
bool test_hole_filling()
{
  View v;
  v.azimuth_deg = -90.;
  v.elevation_deg = 90.;
  v.width = 400;
  v.height = 300;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(0., 2.), uy(0., 1.);
  std::vector<Vec3> pts{Vec3{0., 0., 0.}, Vec3{2., 1., 0.}};
  while (pts.size() < 14000) pts.push_back(Vec3{ux(rng), uy(rng), 0.});
  const double spacing = average_spacing(pts);
  const Bounding_box box = rv3_tool::bounding_box(pts);
  const double x_lo = 16., x_hi = 384., y_lo = 58., y_hi = 242.; // as in test_plane_fills_rectangle
  const double border = 6.; // about 3 splat radii: the ragged rim of a random sample is not a hole
  double fraction[2];
  for (int fill = 0; fill < 2; ++fill) {
    Renderer r(v, box);
    r.set_hole_filling(fill == 1);
    r.draw_points(pts, std::vector<Vec3>(pts.size(), Vec3{0., 0., 1.}), {Rgb{90, 140, 200}}, 0.7 * spacing);
    CHECK(0.7 * spacing * r.pixels_per_unit() < 2.); // so that no splat passes the 2-pixel margin
    std::size_t inside = 0, covered = 0, stray = 0;
    for (int y = 0; y < v.height; ++y)
      for (int x = 0; x < v.width; ++x) {
        const bool bg = r.image().pixel(x, y) == v.background;
        if (x >= x_lo + border && x + 1 <= x_hi - border && y >= y_lo + border && y + 1 <= y_hi - border) {
          ++inside;
          covered += !bg;
        } else if (x + 1 < x_lo - 2 || x > x_hi + 2 || y + 1 < y_lo - 2 || y > y_hi + 2) {
          stray += !bg;
        }
      }
    fraction[fill] = double(covered) / double(inside);
    CHECK_MSG(stray == 0, stray);
  }
  std::cout << "  random plane, splats 0.7 x average spacing: interior covered " << 100. * fraction[0] << "% without, "
            << 100. * fraction[1] << "% with hole filling" << std::endl;
  CHECK(fraction[0] < 0.995); // the case needs filling at all
  CHECK(fraction[1] >= 0.999);

  // A front patch with a 0.2 x 0.2 square hole over a back patch: the back shows through, background elsewhere.
  std::vector<Vec3> front, back;
  for (const Vec3& p : grid_plane(0., 1., 0., 1., 0.5, 90, 90))
    if (std::abs(p[0] - 0.5) > 0.1 || std::abs(p[1] - 0.5) > 0.1) front.push_back(p);
  for (const Vec3& p : grid_plane(0., 0.5, 0., 1., 0., 45, 90)) back.push_back(p); // under the hole's left half
  v.width = v.height = 300;
  Renderer r(v, Bounding_box{Vec3{0., 0., 0.}, Vec3{1., 1., 0.5}});
  r.draw_points(back, {}, {Rgb{0, 0, 200}}, 0.01);
  r.draw_points(front, {}, {Rgb{200, 0, 0}}, 0.01);
  double x, y, z;
  r.project(Vec3{0.45, 0.5, 0.5}, x, y, z);
  CHECK(r.image().pixel(int(x), int(y)) == (Rgb{0, 0, 200}));
  r.project(Vec3{0.55, 0.5, 0.5}, x, y, z);
  CHECK(r.image().pixel(int(x), int(y)) == v.background);
  r.project(Vec3{0.3, 0.5, 0.5}, x, y, z);
  CHECK(r.image().pixel(int(x), int(y)) == (Rgb{200, 0, 0}));
  std::cout << "hole filling: OK" << std::endl;
  return true;
}

// The nearer of two overlapping patches wins whatever the drawing order, with and without normals.
bool test_depth_buffer()
{
  View v;
  v.azimuth_deg = -90.;
  v.elevation_deg = 90.;
  v.width = 200;
  v.height = 200;
  const std::vector<Vec3> front = grid_plane(0., 1., 0., 1., 0.5, 60, 60), back = grid_plane(0., 1., 0., 1., 0., 60, 60);
  const Bounding_box box{Vec3{0., 0., 0.}, Vec3{1., 1., 0.5}};
  const Rgb red{220, 0, 0}, blue{0, 0, 220};
  for (int order = 0; order < 2; ++order)
    for (int shaded = 0; shaded < 2; ++shaded) {
      Renderer r(v, box);
      const std::vector<Vec3> n = shaded ? std::vector<Vec3>(front.size(), Vec3{0., 0., 1.}) : std::vector<Vec3>();
      if (order == 0) {
        r.draw_points(front, n, {red}, 0.02);
        r.draw_points(back, n, {blue}, 0.02);
      } else {
        r.draw_points(back, n, {blue}, 0.02);
        r.draw_points(front, n, {red}, 0.02);
      }
      double cx, cy, cz, ex, ey, ez;
      r.project(Vec3{0.1, 0.1, 0.5}, cx, cy, cz);
      r.project(Vec3{0.9, 0.9, 0.5}, ex, ey, ez);
      std::size_t n_red = 0, n_other = 0;
      for (int y = int(std::min(cy, ey)); y <= int(std::max(cy, ey)); ++y)
        for (int x = int(std::min(cx, ex)); x <= int(std::max(cx, ex)); ++x)
          (r.image().pixel(x, y) == red ? n_red : n_other) += 1;
      CHECK_MSG(n_other == 0 && n_red > 1000, "order " << order << " shaded " << shaded << ": " << n_other);
    }
  std::cout << "depth buffer: OK" << std::endl;
  return true;
}

// Lambert: with intensity = a + (1 - a) |cos|, a = 0.3, a 60-degree tilt gives 0.3 + 0.7 * 0.5 = 0.65.
bool test_shading()
{
  View v;
  v.elevation_deg = 90.;
  v.width = 120;
  v.height = 120;
  const std::vector<Vec3> pts = grid_plane(0., 1., 0., 1., 0., 40, 40);
  const Bounding_box box = rv3_tool::bounding_box(pts);
  const double t = 60. * pi / 180.;
  const Vec3 facing{0., 0., 1.}, tilted{std::sin(t), 0., std::cos(t)}, tilted_flipped{-std::sin(t), 0., -std::cos(t)};
  const Rgb white{255, 255, 255}, orange{240, 160, 40};
  auto centre_pixel = [&](const Vec3& n, Rgb c) {
    Renderer r(v, box);
    r.draw_points(pts, std::vector<Vec3>(pts.size(), n), {c}, 0.03);
    return r.image().pixel(60, 60);
  };
  CHECK(Renderer::ambient == 0.3);
  const Rgb a = centre_pixel(facing, white), b = centre_pixel(tilted, white), c = centre_pixel(tilted_flipped, white);
  CHECK_MSG(a == white, rgb_string(a));
  const double expected = 255. * 0.65; // 165.75
  CHECK_MSG(std::abs(b.r - expected) <= 0.5 && b.r == b.g && b.g == b.b, rgb_string(b));
  CHECK_MSG(b == c, rgb_string(b) << " vs " << rgb_string(c)); // unoriented normals shade alike
  const double ratio = double(b.r) / double(a.r);
  CHECK_MSG(std::abs(ratio - 0.65) < 0.003, ratio);
  const Rgb d = centre_pixel(tilted, orange); // shading modulates each channel
  CHECK_MSG(std::abs(d.r - 240 * 0.65) <= 0.5 && std::abs(d.g - 160 * 0.65) <= 0.5 && std::abs(d.b - 40 * 0.65) <= 0.5,
            rgb_string(d));
  const Rgb e = centre_pixel(Vec3{0., 0., 0.}, orange); // a null normal leaves the colour unchanged
  CHECK_MSG(e == orange, rgb_string(e));
  std::cout << "Lambert shading (expected ratio 0.65 at 60 degrees): measured " << ratio << ": OK" << std::endl;
  return true;
}

// A line on a patch is drawn, the same line behind it is not, and a line off the patch is drawn anyway.
bool test_polyline_on_and_behind_plane()
{
  View v;
  v.elevation_deg = 90.;
  v.azimuth_deg = -90.;
  v.width = 300;
  v.height = 300;
  const std::vector<Vec3> pts = grid_plane(0., 1., 0., 1., 0., 80, 80);
  const Bounding_box box{Vec3{-0.2, 0., -1.}, Vec3{1., 1., 0.}};
  const Rgb grey{180, 180, 180}, green{0, 200, 0};
  for (int shaded = 0; shaded < 2; ++shaded) {
    Renderer r(v, box);
    const std::vector<Vec3> n = shaded ? std::vector<Vec3>(pts.size(), Vec3{0., 0., 1.}) : std::vector<Vec3>();
    r.draw_points(pts, n, {grey}, 0.01);
    CHECK(r.line_depth_bias() < 0.05);
    r.draw_polyline({Vec3{0.1, 0.3, 0.}, Vec3{0.5, 0.3, 0.}, Vec3{0.9, 0.3, 0.}}, green);
    r.draw_polyline({Vec3{0.1, 0.7, -0.1}, Vec3{0.9, 0.7, -0.1}}, green); // 0.1 behind
    r.draw_polyline({Vec3{-0.1, 0.1, -1.}, Vec3{-0.1, 0.9, -1.}}, green); // far behind, but nothing in front
    int on = 0, behind = 0, beside = 0;
    for (int i = 0; i <= 10; ++i) {
      double x, y, z;
      r.project(Vec3{0.15 + 0.07 * i, 0.3, 0.}, x, y, z);
      on += r.image().pixel(int(x), int(y)) == green;
      r.project(Vec3{0.15 + 0.07 * i, 0.7, -0.1}, x, y, z);
      behind += r.image().pixel(int(x), int(y)) == green;
      r.project(Vec3{-0.1, 0.15 + 0.07 * i, -1.}, x, y, z);
      beside += r.image().pixel(int(x), int(y)) == green;
    }
    CHECK_MSG(on == 11 && behind == 0 && beside == 11, on << " " << behind << " " << beside);
    // The line is about 3 px wide: count fully-green pixels across it.
    double x, y, z;
    r.project(Vec3{0.5, 0.3, 0.}, x, y, z);
    int across = 0;
    for (int dy = -6; dy <= 6; ++dy) across += r.image().pixel(int(x), int(y) + dy) == green;
    CHECK_MSG(across >= 2 && across <= 4, across);
  }
  std::cout << "polyline on / behind a plane: OK" << std::endl;
  return true;
}

// A circle on a sphere, tilted toward the camera: its front half shows, its back half is hidden by the sphere.
bool test_polyline_on_sphere()
{
  const View v; // the tool's default view
  std::vector<Vec3> p, n;
  fibonacci_sphere(20000, 1., p, n);
  const double spacing = std::sqrt(4. * pi / 20000.); // about the grid step of a uniform sample
  const Bounding_box box = rv3_tool::bounding_box(p);
  for (int shaded = 1; shaded >= 0; --shaded) {
    Renderer r(v, box);
    r.draw_points(p, shaded ? n : std::vector<Vec3>(), {Rgb{200, 200, 200}}, 0.8 * spacing);
    const Vec3 &t = r.toward_camera(), &u = r.screen_up(), &s = r.screen_right();
    const Vec3 w{(t[0] + u[0]) / std::sqrt(2.), (t[1] + u[1]) / std::sqrt(2.), (t[2] + u[2]) / std::sqrt(2.)};
    std::vector<Vec3> circle;
    for (int i = 0; i <= 720; ++i) {
      const double a = 2. * pi * i / 720.;
      circle.push_back(Vec3{std::cos(a) * s[0] + std::sin(a) * w[0], std::cos(a) * s[1] + std::sin(a) * w[1],
                            std::cos(a) * s[2] + std::sin(a) * w[2]});
    }
    const Rgb green{0, 255, 0};
    r.draw_polyline(circle, green);
    int front = 0, front_seen = 0, back = 0, back_seen = 0;
    for (const Vec3& c : circle) {
      double x, y, z;
      r.project(c, x, y, z);
      const bool seen = r.image().pixel(int(x), int(y)) == green;
      // Flat discs (no normals) cannot follow the sphere's slope: they are judged away from the silhouette.
      if (z > (shaded ? 0.1 : 0.3)) {
        ++front;
        front_seen += seen;
      } else if (z < -0.2) { // far enough from the front arc on screen (about 0.3 radius)
        ++back;
        back_seen += seen;
      }
    }
    CHECK_MSG(front > 200 && front_seen == front, "shaded " << shaded << ": " << front_seen << " of " << front);
    CHECK_MSG(back > 200 && back_seen == 0, back_seen << " of " << back);
  }
  std::cout << "polyline on a sphere, front shown and back hidden: OK" << std::endl;
  return true;
}

bool test_png_round_trip(const std::string& dir)
{
  View v;
  v.width = 157; // odd sizes catch row-stride mistakes
  v.height = 91;
  v.background = Rgb{10, 20, 30};
  std::vector<Vec3> p, n;
  fibonacci_sphere(3000, 1., p, n);
  std::vector<Rgb> colors;
  for (const Vec3& q : p) colors.push_back(rv3_tool::diverging_color(q[2], 1.));
  Renderer r(v, rv3_tool::bounding_box(p));
  r.draw_points(p, n, colors, 0.06);
  r.draw_polyline({Vec3{-1., 0., 0.}, Vec3{1., 0., 1.}}, Rgb{255, 255, 0}, 2.5);
  const std::string file = dir + "/rv3_roundtrip_test.png";
  std::string error;
  CHECK_MSG(r.image().write_png(file, error), error);
  Image back;
  CHECK_MSG(rv3_tool::read_png(file, back, error), error);
  CHECK(back.width() == 157 && back.height() == 91);
  std::size_t differ = 0;
  for (int y = 0; y < 91; ++y)
    for (int x = 0; x < 157; ++x) differ += back.pixel(x, y) != r.image().pixel(x, y);
  CHECK_MSG(differ == 0, differ);
  std::remove(file.c_str());

  error.clear();
  CHECK(!r.image().write_png("/nonexistent_rv3_dir/sub/x.png", error));
  CHECK(!error.empty());
  std::cout << "  (expected) " << error << std::endl;
  error.clear();
  CHECK(!rv3_tool::read_png("/nonexistent_rv3_dir/x.png", back, error) && !error.empty());
  error.clear();
  CHECK(!Image().write_png(dir + "/rv3_empty.png", error) && !error.empty());

  // side_by_side keeps both images' pixels and fills the rest with the left background.
  const Image a(3, 2, Rgb{1, 2, 3});
  Image b(2, 4, Rgb{9, 9, 9});
  b.set_pixel(1, 3, Rgb{7, 7, 7});
  const Image s = rv3_tool::side_by_side(a, b, 5);
  CHECK(s.width() == 10 && s.height() == 4);
  CHECK(s.pixel(0, 1) == (Rgb{1, 2, 3}) && s.pixel(0, 0) == (Rgb{1, 2, 3}) && s.pixel(4, 0) == (Rgb{1, 2, 3}));
  CHECK(s.pixel(9, 3) == (Rgb{7, 7, 7}) && s.pixel(8, 0) == (Rgb{9, 9, 9}));
  CHECK(s.pixel(-1, 0) == s.background() && s.pixel(10, 0) == s.background());
  std::cout << "PNG round trip, write errors, side_by_side: OK" << std::endl;
  return true;
}

bool test_color_maps()
{
  using rv3_tool::diverging_color;
  using rv3_tool::heat_color;
  using rv3_tool::robust_abs_range;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Rgb white{255, 255, 255};
  CHECK(diverging_color(0., 2.) == white);
  CHECK(diverging_color(-2., 2.) == rv3_tool::diverging_negative_end());
  CHECK(diverging_color(2., 2.) == rv3_tool::diverging_positive_end());
  CHECK(diverging_color(-7., 2.) == rv3_tool::diverging_negative_end());
  CHECK(diverging_color(inf, 2.) == rv3_tool::diverging_positive_end());
  CHECK(diverging_color(nan, 2.) == rv3_tool::undefined_color());
  const Rgb neg = rv3_tool::diverging_negative_end(), pos = rv3_tool::diverging_positive_end();
  CHECK(neg.b > neg.r + 80 && neg.b > neg.g + 80); // blue end is blue
  CHECK(pos.r > pos.g + 80 && pos.r > pos.b + 80); // red end is red
  // From 0 toward either end, the colour darkens monotonically and keeps its hue family.
  double last_neg = luma(white), last_pos = luma(white);
  for (int i = 1; i <= 100; ++i) {
    const Rgb cn = diverging_color(-0.02 * i, 2.), cp = diverging_color(0.02 * i, 2.);
    CHECK(luma(cn) <= last_neg + 1e-9 && luma(cp) <= last_pos + 1e-9);
    CHECK(cn.b >= cn.r && cp.r >= cp.b);
    last_neg = luma(cn);
    last_pos = luma(cp);
  }
  CHECK(diverging_color(0.5, 0.) == pos && diverging_color(-0.5, -1.) == neg && diverging_color(0., 0.) == white);

  // heat_color: strictly increasing luminance (both measures, 1/200 steps), clamped, NaN grey.
  for (int i = 1; i <= 200; ++i) {
    const Rgb c0 = heat_color((i - 1) / 200.), c1 = heat_color(i / 200.);
    CHECK_MSG(luma(c1) > luma(c0) && luminance(c1) > luminance(c0), i << " " << rgb_string(c0) << rgb_string(c1));
  }
  CHECK(heat_color(-1.) == heat_color(0.) && heat_color(3.) == heat_color(1.) && heat_color(inf) == heat_color(1.));
  CHECK(heat_color(nan) == rv3_tool::undefined_color());
  CHECK(luma(heat_color(1.)) - luma(heat_color(0.)) > 150.); // dark to light

  // robust_abs_range: nearest-rank quantile of |finite values|.
  CHECK(robust_abs_range({nan, inf, -3., 1., 2., -inf}, 1.) == 3.);
  CHECK(robust_abs_range({nan, -3., 1., 2.}, 0.5) == 2.);
  std::vector<double> hundred;
  for (int i = 1; i <= 100; ++i) hundred.push_back(i % 2 ? double(i) : -double(i));
  hundred.push_back(nan);
  hundred.push_back(1e300 * 1e300); // inf
  CHECK(robust_abs_range(hundred) == 95.);
  CHECK(robust_abs_range({}) == 1. && robust_abs_range({nan, inf}) == 1.);
  CHECK(robust_abs_range({0., 0., 0.}) == 1.);
  CHECK(robust_abs_range({0., 0., 0., 0., 4.}, 0.5) == 4.); // quantile 0 falls back to the maximum
  std::cout << "colour maps: OK" << std::endl;
  return true;
}

bool test_million_points()
{
  std::vector<Vec3> p, n;
  fibonacci_sphere(1000000, 1., p, n);
  std::vector<Rgb> colors;
  colors.reserve(p.size());
  for (const Vec3& q : p) colors.push_back(rv3_tool::heat_color(0.5 * (q[2] + 1.)));
  const auto t0 = std::chrono::steady_clock::now();
  Renderer r(View{}, rv3_tool::bounding_box(p));
  r.draw_points(p, n, colors, 0.7 * std::sqrt(4. * pi / 1e6));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "1M points drawn in " << seconds << " s" << std::endl;
  CHECK(seconds < 20.);
  CHECK(r.image().pixel(600, 450) != View{}.background);
  return true;
}

// ---------------------------------------------------------------------------------------------------------------
// Demonstration pictures.

// z = 2 sin x (1 + y / 10): point, normal (upward) and mean curvature, positive on the bumps (convex seen from
// above, the package's sign convention with the upward normal as outward).
struct Sine_sample { Vec3 p, n; double h; };
Sine_sample sine_surface(double x, double y, double amplitude = 2.)
{
  const double f = amplitude * std::sin(x) * (1. + y / 10.), fx = amplitude * std::cos(x) * (1. + y / 10.);
  const double fy = amplitude * std::sin(x) / 10., fxx = -f, fxy = amplitude * std::cos(x) / 10., fyy = 0.;
  const double g = 1. + fx * fx + fy * fy, len = std::sqrt(g);
  const double h_up = ((1. + fy * fy) * fxx - 2. * fx * fy * fxy + (1. + fx * fx) * fyy) / (2. * g * len);
  return Sine_sample{Vec3{x, y, f}, Vec3{-fx / len, -fy / len, 1. / len}, -h_up};
}

bool write(const Image& im, const std::string& file)
{
  std::string error;
  if (!im.write_png(file, error)) {
    std::cerr << error << std::endl;
    return false;
  }
  std::cout << "  wrote " << file << std::endl;
  return true;
}

// Abscissae 0 = x_0 < ... < x_{n-1} = 2 pi evenly spaced in arc length along the profile z = a sin x, so that a
// grid over (x, y) has nearly square cells on the surface (a grid even in x has cells 2.4 times longer than wide).
std::vector<double> arc_length_abscissae(double a, int n)
{
  const int m = 20000;
  std::vector<double> s(m + 1, 0.);
  for (int i = 1; i <= m; ++i) {
    const double x = 2. * pi * (i - 0.5) / m, fx = a * std::cos(x);
    s[i] = s[i - 1] + std::sqrt(1. + fx * fx) * 2. * pi / m;
  }
  std::vector<double> xs;
  for (int k = 0; k < n; ++k) {
    const double target = s[m] * k / (n - 1);
    const std::size_t i = std::size_t(std::lower_bound(s.begin(), s.end(), target) - s.begin());
    const std::size_t j = std::max<std::size_t>(i, 1);
    const double w = (target - s[j - 1]) / std::max(s[j] - s[j - 1], 1e-300);
    xs.push_back(2. * pi * (double(j - 1) + std::clamp(w, 0., 1.)) / m);
  }
  return xs;
}

bool render_pictures(const std::string& dir)
{
  // Sine surface on a 158 x 50 grid (7900 points) even in arc length, and 7900 uniformly random points.
  std::vector<Vec3> gp, gn, rp, rn;
  std::vector<double> gh, rh;
  const std::vector<double> xs = arc_length_abscissae(2.16, 158);
  for (int j = 0; j < 50; ++j)
    for (double x : xs) {
      const Sine_sample s = sine_surface(x, pi * j / 49.);
      gp.push_back(s.p);
      gn.push_back(s.n);
      gh.push_back(s.h);
    }
  // Random points uniform on the surface (up to the y-dependence of the amplitude): uniform in arc length.
  const std::vector<double> fine = arc_length_abscissae(2.16, 4001);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> us(0., 4000.), uy(0., pi);
  for (std::size_t i = 0; i < gp.size(); ++i) {
    const double u = us(rng);
    const std::size_t k = std::min<std::size_t>(std::size_t(u), 3999);
    const Sine_sample s = sine_surface(fine[k] + (u - double(k)) * (fine[k + 1] - fine[k]), uy(rng));
    rp.push_back(s.p);
    rn.push_back(s.n);
    rh.push_back(s.h);
  }
  const double gs = average_spacing(gp), rs = average_spacing(rp);
  std::cout << "  sine surface: average spacing (k = 6) grid " << gs << ", random " << rs << std::endl;
  const Bounding_box box = rv3_tool::bounding_box(gp);
  const double range = rv3_tool::robust_abs_range(gh);
  std::vector<Rgb> gc, rc;
  for (double h : gh) gc.push_back(rv3_tool::diverging_color(h, range));
  for (double h : rh) rc.push_back(rv3_tool::diverging_color(h, range));
  std::vector<Vec3> ridge, behind;
  for (int j = 0; j <= 100; ++j) {
    ridge.push_back(sine_surface(pi / 2., pi * j / 100.).p);
    behind.push_back(sine_surface(3. * pi / 2., pi * j / 100.).p); // valley line, partly hidden by the bump
  }
  bool ok = true;
  for (double factor : {0.6, 0.7, 0.8, 1.0, 1.4}) {
    Renderer r(View{}, box);
    r.draw_points(gp, gn, gc, factor * gs);
    r.draw_polyline(ridge, Rgb{20, 20, 20});
    r.draw_polyline(behind, Rgb{0, 160, 0});
    Renderer q(View{}, box);
    q.draw_points(rp, rn, rc, factor * rs);
    q.draw_polyline(ridge, Rgb{20, 20, 20});
    q.draw_polyline(behind, Rgb{0, 160, 0});
    const std::string f = std::to_string(int(std::lround(factor * 10)));
    const std::string name = "/sine_mean_curvature_f" + std::string(factor < 1. ? "0" : "") + f + ".png";
    ok = write(rv3_tool::side_by_side(r.image(), q.image()), dir + name) && ok;
  }
  {
    // Unshaded heat map of |H| (the EPD-like picture), grid sample.
    Renderer r(View{}, box);
    std::vector<Rgb> hc;
    const double hr = rv3_tool::robust_abs_range(gh);
    for (double h : gh) hc.push_back(rv3_tool::heat_color(std::abs(h) / hr));
    r.draw_points(gp, {}, hc, 0.7 * gs);
    ok = write(r.image(), dir + "/sine_heat_unshaded.png") && ok;
  }
  {
    // Before / after: the same points lifted from amplitude 2 to 3 (as an enhancement moves them), one camera
    // for both, uniform colour so that only shading shows the shape; each cloud with its own spacing.
    std::vector<Vec3> ap, an;
    for (const Vec3& p : gp) {
      const Sine_sample s = sine_surface(p[0], p[1], 3.);
      ap.push_back(s.p);
      an.push_back(s.n);
    }
    const Bounding_box both = rv3_tool::united(box, rv3_tool::bounding_box(ap));
    Renderer before(View{}, both), after(View{}, both);
    before.draw_points(gp, gn, {Rgb{230, 230, 230}}, 0.7 * gs);
    after.draw_points(ap, an, {Rgb{230, 230, 230}}, 0.7 * average_spacing(ap));
    ok = write(rv3_tool::side_by_side(before.image(), after.image()), dir + "/sine_before_after.png") && ok;
  }
  {
    // Sphere with a tilted circle: the front arc visible, the back arc hidden.
    std::vector<Vec3> p, n;
    fibonacci_sphere(20000, 1., p, n);
    std::vector<Rgb> c;
    for (const Vec3& q : p) c.push_back(rv3_tool::heat_color(0.5 * (q[2] + 1.)));
    Renderer r(View{}, rv3_tool::bounding_box(p));
    r.draw_points(p, n, c, 0.7 * average_spacing(p));
    std::vector<Vec3> equator, meridian;
    for (int i = 0; i <= 360; ++i) {
      const double a = 2. * pi * i / 360.;
      equator.push_back(Vec3{std::cos(a), std::sin(a), 0.});
      meridian.push_back(Vec3{std::cos(a), 0., std::sin(a)});
    }
    r.draw_polyline(equator, Rgb{220, 30, 30});
    r.draw_polyline(meridian, Rgb{255, 255, 255});
    ok = write(r.image(), dir + "/sphere_lines.png") && ok;
  }
  return ok;
}

// splat_radius_of() (splat_spacing.h) in a tilted plane, with the samples turned by 25 degrees against the axes:
// - a square grid of step a (rho = (4 a + 2 a sqrt 2) / 6, the mean distance to the 6 nearest): every 45-degree
//   sector of the plane holds one of the 8 neighbours at a or a sqrt 2, so the coverage radius lies in
//   [a, a sqrt 2] < 3 rho: isotropic, splats of 0.75 rho;
// - scan lines G apart, dense along each line (step G / 15, rho = 2 G / 15): the sectors away from the point's
//   own line reach the next line at G, or at G / sin 45 degrees and half a step beyond for a sector that ends
//   at 45 degrees from the line: coverage in [G, sqrt 2 G + G / 15], anisotropic, splats of half of it.
bool test_splat_radius()
{
  const double c = std::cos(0.4363), s = std::sin(0.4363);  // 25 degrees in the plane
  const Vec3 e1{c, s * 0.8, s * 0.6}, e2{-s, c * 0.8, c * 0.6};  // orthonormal, in the plane of normal (0, -0.6, 0.8)
  auto plane_cloud = [&](double step_u, double step_v, int nu, int nv) {
    std::vector<Vec3> p;
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const double u = i * step_u, v = j * step_v;
        p.push_back(Vec3{u * e1[0] + v * e2[0], u * e1[1] + v * e2[1], u * e1[2] + v * e2[2]});
      }
    return p;
  };
  const double a = 0.1, rho_grid = (4. + 2. * std::sqrt(2.)) * a / 6.;
  const double grid = rv3_tool::splat_radius_of(plane_cloud(a, a, 60, 60), rho_grid);
  CHECK_MSG(std::abs(grid - 0.75 * rho_grid) < 1e-12, "grid splat " << grid);
  const double G = 0.3, rho_scans = 2. * G / 15.;
  const double scans = rv3_tool::splat_radius_of(plane_cloud(G / 15., G, 600, 30), rho_scans);
  CHECK_MSG(scans >= 0.5 * G * (1. - 1e-9) && scans <= 0.5 * (std::sqrt(2.) * G + G / 15.), "scan-line splat " << scans);
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  bool ok = true;
  ok = test_camera_convention() && ok;
  ok = test_plane_fills_rectangle() && ok;
  ok = test_hole_filling() && ok;
  ok = test_depth_buffer() && ok;
  ok = test_shading() && ok;
  ok = test_polyline_on_and_behind_plane() && ok;
  ok = test_polyline_on_sphere() && ok;
  ok = test_png_round_trip(argc > 1 ? std::string(argv[1]) : std::filesystem::temp_directory_path().string()) && ok;
  ok = test_color_maps() && ok;
  ok = test_splat_radius() && ok;
  ok = test_million_points() && ok;
  if (argc > 1) ok = render_pictures(argv[1]) && ok;
  std::cout << (ok ? "All renderer tests passed" : "Some renderer tests FAILED") << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
