// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The parts of the paper's experiments (section 6; make_paper_figures.sh) that the program ridge_valley_3
// does not do itself: the analytic surfaces it cannot generate, the measures that compare its outputs with
// the analytic truth, and pictures of point subsets (a thresholded band, the detected feature points).
// It reads the program's ASCII PLY outputs (`--ascii`) and draws with the program's renderer
// (rv3_tool/png_renderer.h), so that every picture of the manual shares one look.
//
//   paper_figure_data surface ridges|sqrt|crest|strip OUT.xyz [--spacing S] [--normal-noise DEG] [--seed N]
//       a jittered grid with the analytic normals (x y z nx ny nz), normals turned by a random angle up to
//       DEG degrees; ridges: z = A sin(B x) of period --period spacings (default 8) and amplitude
//       --amplitude spacings (default 1.5) (Fig. 8); sqrt: z = --height * sin(sqrt(x)); crest: an
//       asymmetric crest (Fig. 9); strip: a wavy ridge z = A exp(-(y - c sin x)^2 / 2w^2) (Fig. 10)
//   paper_figure_data band POINTS.ply --lines X:T,... --spacing RHO [--png OUT --view AZ,EL --size WxH]
//       the threshold truncation of Fig. 5(b): |H| above the weakest curvature found on the true lines
//   paper_figure_data score FEATURES.ply --lines X:T,... --spacing RHO [--y-range Y0,Y1]
//       feature points against true lines parallel to the y axis (X: abscissa, T: r ridge or v valley)
//   paper_figure_data overlay CLOUD.ply MARKS.ply OUT.png [--view AZ,EL --size WxH --box X0,X1,Y0,Y1 --fill 0|1]
//       the cloud in grey with the marks (feature points, or nodes) in red (ridge) and blue (valley)
//   paper_figure_data slide BEFORE.ply AFTER.ply --spacing RHO --near-x X [--width W] [--png OUT ...]
//       the moves (3D, lateral in xy, along z), and the largest hole near the line x = X (Fig. 9), AFTER
//       point i being BEFORE's i
//   paper_figure_data fold BEFORE.ply AFTER.ply --spacing RHO
//       the largest normal jump between neighbours over the moved points (Fig. 10)
//   paper_figure_data deviation REF.ply CLOUD.ply OUT.png --spacing RHO [--range R]
//       CLOUD coloured by the distance of its point i to REF's point i, bright from R rho on (Fig. 10)
//   paper_figure_data join A.png B.png ... OUT.png
//       the pictures side by side
//
// Every measure is printed as "key value" lines that the script turns into a table. Lengths in rho.

#include <rv3_tool/png_renderer.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Random.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

typedef CGAL::Simple_cartesian<double> K;
typedef K::Point_3 Point;
typedef CGAL::Search_traits_3<K> Traits;
typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
typedef rv3_tool::Vec3 Vec3;
const double pi = 3.14159265358979323846;

// ------------------------------------------------------------------------------------------------
// the vertex element of an ASCII PLY file, every property as a double column

struct Cloud
{
  std::vector<std::string> names;
  std::vector<std::vector<double> > rows;
  int column(const std::string& name) const
  {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return int(i);
    return -1;
  }
  double get(std::size_t row, int col) const { return col < 0 ? 0. : rows[row][std::size_t(col)]; }
  Vec3 position(std::size_t i) const { return Vec3{rows[i][0], rows[i][1], rows[i][2]}; }
  Vec3 normal(std::size_t i) const
  {
    const int c = column("nx");
    return c < 0 ? Vec3{0., 0., 1.} : Vec3{rows[i][std::size_t(c)], rows[i][std::size_t(c) + 1], rows[i][std::size_t(c) + 2]};
  }
  std::size_t size() const { return rows.size(); }
};

Cloud read_ply(const std::string& file)
{
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file);
  Cloud c;
  std::string line;
  std::size_t count = 0;
  bool in_vertex = false;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string word;
    s >> word;
    if (word == "format") {
      std::string f;
      s >> f;
      if (f != "ascii") throw std::runtime_error(file + ": binary PLY; run the program with --ascii");
    } else if (word == "element") {
      std::string name;
      s >> name;
      in_vertex = name == "vertex";
      if (in_vertex) s >> count;
    } else if (word == "property" && in_vertex) {
      std::string type, name;
      s >> type >> name;
      c.names.push_back(name);
    } else if (word == "end_header") break;
  }
  c.rows.assign(count, std::vector<double>(c.names.size(), 0.));
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = 0; j < c.names.size(); ++j) in >> c.rows[i][j];
  if (!in) throw std::runtime_error(file + ": truncated vertex list");
  return c;
}

// ------------------------------------------------------------------------------------------------
// options: "--key value" pairs after the positional arguments

struct Args
{
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  Args(int argc, char** argv, int first)
  {
    for (int i = first; i < argc; ++i) {
      const std::string a = argv[i];
      const std::size_t eq = a.find('=');
      if (a.size() > 2 && a.compare(0, 2, "--") == 0 && eq != std::string::npos) options[a.substr(2, eq - 2)] = a.substr(eq + 1);
      else if (a.size() > 2 && a.compare(0, 2, "--") == 0 && i + 1 < argc) options[a.substr(2)] = argv[++i];
      else positional.push_back(a);
    }
  }
  double number(const std::string& key, double fallback) const
  {
    auto it = options.find(key);
    return it == options.end() ? fallback : std::atof(it->second.c_str());
  }
  std::string text(const std::string& key, const std::string& fallback = "") const
  {
    auto it = options.find(key);
    return it == options.end() ? fallback : it->second;
  }
  const std::string& at(std::size_t i) const
  {
    if (i >= positional.size()) throw std::runtime_error("missing argument " + std::to_string(i + 1));
    return positional[i];
  }
};

std::vector<double> numbers(const std::string& list)
{
  std::vector<double> v;
  std::stringstream s(list);
  std::string item;
  while (std::getline(s, item, ',')) v.push_back(std::atof(item.c_str()));
  return v;
}

// true lines parallel to the y axis: "X:r,X:v,..."
struct True_line { double x; int type; };
std::vector<True_line> true_lines(const std::string& list)
{
  std::vector<True_line> v;
  std::stringstream s(list);
  std::string item;
  while (std::getline(s, item, ',')) {
    const std::size_t colon = item.find(':');
    v.push_back(True_line{std::atof(item.substr(0, colon).c_str()),
                          colon != std::string::npos && item.substr(colon + 1) == "v" ? -1 : 1});
  }
  return v;
}

// distance in x to the nearest true line (of the given type, or any if type == 0)
double line_distance(const std::vector<True_line>& lines, double x, int type, std::size_t* which = nullptr)
{
  double best = 1e300;
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (type == 0 || lines[k].type == type)
      if (std::abs(x - lines[k].x) < best) { best = std::abs(x - lines[k].x); if (which) *which = k; }
  return best;
}

// ------------------------------------------------------------------------------------------------
// pictures

struct Picture
{
  rv3_tool::View view;
  Picture(const Args& a)
  {
    const std::vector<double> v = numbers(a.text("view", "30,35"));
    if (v.size() == 2) { view.azimuth_deg = v[0]; view.elevation_deg = v[1]; }
    const std::string size = a.text("size", "800x600");
    const std::size_t x = size.find('x');
    view.width = std::atoi(size.substr(0, x).c_str());
    view.height = std::atoi(size.substr(x + 1).c_str());
  }
};

// the points inside the optional --box X0,X1,Y0,Y1 (a zoom on a part of the cloud)
std::vector<std::size_t> in_box(const Cloud& c, const Args& a)
{
  const std::vector<double> b = numbers(a.text("box", ""));
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3 p = c.position(i);
    if (b.size() == 4 && (p[0] < b[0] || p[0] > b[1] || p[1] < b[2] || p[1] > b[3])) continue;
    kept.push_back(i);
  }
  return kept;
}

// draws the cloud, each point in `colors[i]`, shaded by its normal; marks (if any) as larger discs
void draw(const Cloud& c, const std::vector<rv3_tool::Rgb>& colors, const Args& a, const std::string& png, double rho,
          const Cloud* marks = nullptr)
{
  const std::vector<std::size_t> kept = in_box(c, a);
  std::vector<Vec3> pos, nor, mpos, mnor;
  std::vector<rv3_tool::Rgb> col, mcol;
  for (std::size_t i : kept) { pos.push_back(c.position(i)); nor.push_back(c.normal(i)); col.push_back(colors[i]); }
  const std::vector<double> b = numbers(a.text("box", ""));
  if (marks) {
    const int t = marks->column("feature_type");
    for (std::size_t i = 0; i < marks->size(); ++i) {
      const Vec3 p = marks->position(i);
      if (b.size() == 4 && (p[0] < b[0] || p[0] > b[1] || p[1] < b[2] || p[1] > b[3])) continue;
      mpos.push_back(p);
      mnor.push_back(marks->normal(i));
      mcol.push_back(marks->get(i, t) < 0 ? rv3_tool::Rgb{40, 80, 220} : rv3_tool::Rgb{220, 40, 40});
    }
  }
  Picture pic(a);
  rv3_tool::Renderer r(pic.view, rv3_tool::bounding_box(pos));
  // --fill 0: no hole filling, for the pictures of the holes that sliding opens
  r.set_hole_filling(a.number("fill", 1.) != 0.);
  r.draw_points(pos, nor, col, 0.75 * rho);
  // the marks are drawn after the cloud and a little larger, so that they cover the points they lie on
  if (!mpos.empty()) {
    r.draw_points(mpos, mnor, mcol, 0.9 * rho);
  }
  std::string error;
  if (!r.image().write_png(png, error)) throw std::runtime_error(error);
}

// ------------------------------------------------------------------------------------------------
// surfaces

struct Height_field
{
  virtual ~Height_field() {}
  virtual double z(double x, double y) const = 0;
  // gradient by central differences: exact enough for normals (step 1e-6 of the extent)
  Vec3 normal(double x, double y) const
  {
    const double h = 1e-6;
    const double zx = (z(x + h, y) - z(x - h, y)) / (2. * h), zy = (z(x, y + h) - z(x, y - h)) / (2. * h);
    const double n = std::sqrt(zx * zx + zy * zy + 1.);
    return Vec3{-zx / n, -zy / n, 1. / n};
  }
};

struct Close_ridges : Height_field
{
  double a, b;
  double z(double x, double) const override { return a * std::sin(b * x); }
};
struct Sqrt_sine : Height_field
{
  double h = 1.;
  double z(double x, double) const override { return h * std::sin(std::sqrt(std::max(x, 0.))); }
};
// an asymmetric crest at x = c, of width w, rising with slope 1.5 and falling with slope 0.5 (the shape of
// z = sin(sqrt(x)), whose curvature peaks at its steep end rather than at its crest)
struct Asymmetric_crest : Height_field
{
  double c = 1.2, w = 0.1;
  double z(double x, double) const override
  {
    const double u = (x - c) / w;
    // w ln cosh(u), written so that it does not overflow for large |u|
    const double lc = std::abs(u) + std::log1p(std::exp(-2. * std::abs(u))) - std::log(2.);
    return 0.5 * (x - c) - w * lc;
  }
};
struct Wavy_strip : Height_field
{
  double a, c, w;
  double z(double x, double y) const override
  {
    const double d = y - c * std::sin(x);
    return a * std::exp(-d * d / (2. * w * w));
  }
};

// turns `n` by an angle up to `max_deg` about a random axis orthogonal to it
Vec3 perturbed(const Vec3& n, double max_deg, CGAL::Random& rnd)
{
  if (max_deg <= 0.) return n;
  Vec3 t{rnd.get_double(-1, 1), rnd.get_double(-1, 1), rnd.get_double(-1, 1)};
  const double d = t[0] * n[0] + t[1] * n[1] + t[2] * n[2];
  for (int i = 0; i < 3; ++i) t[i] -= d * n[i];
  const double tl = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  if (tl < 1e-12) return n;
  const double ang = rnd.get_double(0., max_deg) * pi / 180.;
  Vec3 m;
  for (int i = 0; i < 3; ++i) m[i] = std::cos(ang) * n[i] + std::sin(ang) * t[i] / tl;
  return m;
}

int surface(const Args& a)
{
  const std::string kind = a.at(0), out_file = a.at(1);
  CGAL::Random rnd(unsigned(a.number("seed", 1)));
  double x0 = 0., x1 = 1., y0 = 0., y1 = 1.;
  double s = a.number("spacing", 0.);
  Close_ridges ridges;
  Sqrt_sine sqrt_sine;
  Wavy_strip strip;
  Asymmetric_crest crest;
  const Height_field* f = nullptr;
  if (kind == "ridges") {
    // period 8 spacings by default: a ridge and the next valley 4 spacings (about 3 rho) apart, so
    // that a neighbourhood of radius 3 to 6 rho holds both and an unscreened fit mixes them
    if (s <= 0.) s = 0.02;
    ridges.b = 2. * pi / (a.number("period", 8.) * s);
    ridges.a = a.number("amplitude", 1.5) * s;
    x1 = 6. * a.number("period", 8.) * s;    // six periods
    y1 = 60. * s;
    f = &ridges;
  } else if (kind == "sqrt") {
    if (s <= 0.) s = 0.03;
    // the ridge at x = pi^2/4, steeper on its left than on its right; from x = 0.5 on, where the
    // slope is finite; --height scales z (the crest is gentle at height 1: curvature 0.1)
    sqrt_sine.h = a.number("height", 1.);
    x0 = 0.5;
    x1 = 7.;
    y1 = 2.;
    f = &sqrt_sine;
  } else if (kind == "crest") {
    if (s <= 0.) s = 0.02;
    x1 = 3.;
    y1 = 1.5;
    f = &crest;
  } else if (kind == "strip") {
    if (s <= 0.) s = 0.03;
    strip.a = 0.4; strip.c = 0.5; strip.w = 0.35;
    x1 = 2. * pi;
    y0 = -1.8; y1 = 1.8;
    f = &strip;
  } else throw std::runtime_error("unknown surface " + kind);
  const double noise_deg = a.number("normal-noise", 0.);
  std::ofstream out(out_file);
  out.precision(10);
  std::size_t n = 0;
  // a grid jittered by a tenth of the spacing: regular like a scan, without exact ties in the fits
  for (double y = y0; y <= y1 + 1e-12; y += s)
    for (double x = x0; x <= x1 + 1e-12; x += s) {
      const double px = std::clamp(x + rnd.get_double(-0.1, 0.1) * s, x0, x1);
      const double py = std::clamp(y + rnd.get_double(-0.1, 0.1) * s, y0, y1);
      const Vec3 nn = perturbed(f->normal(px, py), noise_deg, rnd);
      out << px << ' ' << py << ' ' << f->z(px, py) << ' ' << nn[0] << ' ' << nn[1] << ' ' << nn[2] << '\n';
      ++n;
    }
  std::printf("points %zu\nspacing %.6g\n", n, s);
  if (kind == "ridges") {
    // true lines: ridges at B x = pi/2 + 2 pi k, valleys at 3 pi/2 + 2 pi k
    std::printf("lines ");
    bool first = true;
    for (int k = 0; k < 16; ++k) {
      const double x = (pi / 2. + k * pi) / ridges.b;
      if (x > x1) break;
      std::printf("%s%.9g:%c", first ? "" : ",", x, k % 2 ? 'v' : 'r');
      first = false;
    }
    std::printf("\n");
  }
  return EXIT_SUCCESS;
}

// ------------------------------------------------------------------------------------------------
// Fig. 5(b): threshold truncation

int band(const Args& a)
{
  const Cloud c = read_ply(a.at(0));
  const std::vector<True_line> lines = true_lines(a.text("lines"));
  const double rho = a.number("spacing", 1.);
  const int hcol = c.column("mean_curvature");
  if (hcol < 0) throw std::runtime_error("no mean_curvature in " + a.at(0));
  // the curvature the threshold must keep: the weakest |H| of the points on the true lines (within
  // rho/2), at its 5th percentile so that one bad fit at the border does not set it
  std::vector<double> on_line;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (line_distance(lines, c.rows[i][0], 0) < 0.5 * rho) on_line.push_back(std::abs(c.get(i, hcol)));
  std::sort(on_line.begin(), on_line.end());
  if (on_line.empty()) throw std::runtime_error("no point on the true lines");
  const double t_low = on_line[on_line.size() / 20], t_mid = on_line[on_line.size() / 2];
  auto above = [&](double t, double* width, double* coverage, std::size_t* near) {
    std::size_t n = 0;
    *near = 0;
    double far = 0.;
    double ymin = 1e300, ymax = -1e300;
    for (std::size_t i = 0; i < c.size(); ++i) { ymin = std::min(ymin, c.rows[i][1]); ymax = std::max(ymax, c.rows[i][1]); }
    const std::size_t bins = std::max<std::size_t>(1, std::size_t(std::ceil((ymax - ymin) / rho)));
    std::vector<std::vector<char> > cov(lines.size(), std::vector<char>(bins, 0));
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (std::abs(c.get(i, hcol)) < t) continue;
      ++n;
      std::size_t k = 0;
      const double d = line_distance(lines, c.rows[i][0], 0, &k);
      far = std::max(far, d);
      if (d < rho) ++*near;
      if (d < 0.5 * rho) cov[k][std::min<std::size_t>(bins - 1, std::size_t((c.rows[i][1] - ymin) / rho))] = 1;
    }
    // coverage: fraction of the true lines' length, in bins of one rho along y, that holds a point
    std::size_t hit = 0, all = 0;
    for (const auto& v : cov)
      for (std::size_t j = 0; j < v.size(); ++j) {
        ++all;
        if (v[j]) ++hit;
      }
    *width = far / rho;
    *coverage = double(hit) / double(all);
    return n;
  };
  double w_low, c_low, w_mid, c_mid;
  std::size_t near_low, near_mid;
  const std::size_t n_low = above(t_low, &w_low, &c_low, &near_low), n_mid = above(t_mid, &w_mid, &c_mid, &near_mid);
  std::printf("points %zu\nthreshold_low %.6g\nabove_low %zu\nnear_low %zu\nband_halfwidth_low_rho %.2f\ncoverage_low %.3f\n"
              "threshold_mid %.6g\nabove_mid %zu\nnear_mid %zu\nband_halfwidth_mid_rho %.2f\ncoverage_mid %.3f\n",
              c.size(), t_low, n_low, near_low, w_low, c_low, t_mid, n_mid, near_mid, w_mid, c_mid);
  if (!a.text("png").empty()) {
    std::vector<rv3_tool::Rgb> colors(c.size(), rv3_tool::Rgb{200, 200, 200});
    for (std::size_t i = 0; i < c.size(); ++i)
      if (std::abs(c.get(i, hcol)) >= t_low) colors[i] = c.get(i, hcol) > 0 ? rv3_tool::Rgb{220, 60, 40} : rv3_tool::Rgb{50, 90, 220};
    draw(c, colors, a, a.text("png"), rho);
  }
  return EXIT_SUCCESS;
}

// feature points against the true lines: how many lie on them, how far, how much of them is found
int score(const Args& a)
{
  const Cloud f = read_ply(a.at(0));
  const std::vector<True_line> lines = true_lines(a.text("lines"));
  const double rho = a.number("spacing", 1.);
  const std::vector<double> yr = numbers(a.text("y-range", ""));
  const int t = f.column("feature_type");
  std::size_t on = 0, wrong_type = 0, off = 0;
  double sq = 0.;
  const std::size_t bins = yr.size() == 2 ? std::max<std::size_t>(1, std::size_t(std::ceil((yr[1] - yr[0]) / rho))) : 1;
  std::vector<std::vector<char> > cov(lines.size(), std::vector<char>(bins, 0));
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double x = f.rows[i][0], y = f.rows[i][1];
    const int type = f.get(i, t) < 0 ? -1 : 1;
    std::size_t k = 0;
    const double d = line_distance(lines, x, 0, &k);
    if (d >= rho) { ++off; continue; }
    if (lines[k].type != type) { ++wrong_type; continue; }
    ++on;
    sq += d * d;
    if (yr.size() == 2) cov[k][std::min<std::size_t>(bins - 1, std::size_t(std::max(0., (y - yr[0]) / rho)))] = 1;
  }
  std::size_t hit = 0, all = 0;
  for (const auto& v : cov)
    for (std::size_t j = 0; j < v.size(); ++j) {
      ++all;
      if (v[j]) ++hit;
    }
  std::printf("features %zu\non_line %zu\nwrong_type %zu\noff_line %zu\nrms_offset_rho %.3f\ncoverage %.3f\n", f.size(), on,
              wrong_type, off, on ? std::sqrt(sq / double(on)) / rho : 0., yr.size() == 2 ? double(hit) / double(all) : 0.);
  return EXIT_SUCCESS;
}

int overlay(const Args& a)
{
  const Cloud c = read_ply(a.at(0)), m = read_ply(a.at(1));
  const double rho = a.number("spacing", 0.01);
  draw(c, std::vector<rv3_tool::Rgb>(c.size(), rv3_tool::Rgb{200, 200, 200}), a, a.at(2), rho, &m);
  return EXIT_SUCCESS;
}

// ------------------------------------------------------------------------------------------------
// Fig. 9: lateral sliding and holes

// the largest distance, in the xy plane, from a point of the strip |x - X| < w (away from the cloud's
// border by 2 rho) to the nearest point of `c`: the radius of the largest hole seen from above
double largest_hole(const Cloud& c, double X, double w, double rho)
{
  std::vector<Point> flat;
  double ymin = 1e300, ymax = -1e300;
  for (std::size_t i = 0; i < c.size(); ++i) {
    flat.push_back(Point(c.rows[i][0], c.rows[i][1], 0.));
    ymin = std::min(ymin, c.rows[i][1]);
    ymax = std::max(ymax, c.rows[i][1]);
  }
  Knn::Tree tree(flat.begin(), flat.end());
  double worst = 0.;
  for (double y = ymin + 2. * rho; y <= ymax - 2. * rho; y += 0.2 * rho)
    for (double x = X - w; x <= X + w; x += 0.2 * rho) {
      Knn search(tree, Point(x, y, 0.), 1);
      worst = std::max(worst, std::sqrt(search.begin()->second));
    }
  return worst / rho;
}

int slide(const Args& a)
{
  const Cloud b = read_ply(a.at(0)), c = read_ply(a.at(1));
  if (b.size() != c.size()) throw std::runtime_error("the clouds differ in size");
  const double rho = a.number("spacing", 1.), X = a.number("near-x", 0.), w = a.number("width", 3.) * rho;
  double lateral = 0., lateral_sq = 0., vertical = 0., move = 0., move_sq = 0.;
  std::size_t moved = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double dx = c.rows[i][0] - b.rows[i][0], dy = c.rows[i][1] - b.rows[i][1], dz = c.rows[i][2] - b.rows[i][2];
    if (dx == 0. && dy == 0. && dz == 0.) continue;
    ++moved;
    const double l = std::sqrt(dx * dx + dy * dy);
    lateral = std::max(lateral, l);
    lateral_sq += l * l;
    vertical = std::max(vertical, std::abs(dz));
    move = std::max(move, std::sqrt(l * l + dz * dz));
    move_sq += l * l + dz * dz;
  }
  std::printf("rms_move_rho %.3f\nmax_move_rho %.3f\n", moved ? std::sqrt(move_sq / double(moved)) / rho : 0., move / rho);
  std::printf("moved %zu\nmax_lateral_rho %.3f\nrms_lateral_rho %.3f\nmax_vertical_rho %.3f\nhole_before_rho %.3f\nhole_after_rho %.3f\n",
              moved, lateral / rho, moved ? std::sqrt(lateral_sq / double(moved)) / rho : 0., vertical / rho,
              largest_hole(b, X, w, rho), largest_hole(c, X, w, rho));
  if (!a.text("png").empty())
    draw(c, std::vector<rv3_tool::Rgb>(c.size(), rv3_tool::Rgb{200, 200, 200}), a, a.text("png"), rho);
  return EXIT_SUCCESS;
}

// ------------------------------------------------------------------------------------------------
// Fig. 10: folds

// the unit normal of the plane fitted (PCA) to the k nearest points of `p`
Eigen::Vector3d pca_normal(const Knn::Tree& tree, const Point& p, unsigned k)
{
  Knn search(tree, p, k);
  std::vector<Eigen::Vector3d> q;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& n : search) { q.emplace_back(n.first.x(), n.first.y(), n.first.z()); mean += q.back(); }
  mean /= double(q.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& v : q) cov += (v - mean) * (v - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Vector3d n = es.eigenvectors().col(0);
  return n.z() < 0. ? Eigen::Vector3d(-n) : n;
}

// the 99th percentile and the largest, over the moved points, of the angle between the PCA normal of a
// point and that of its nearest neighbours: a fold is a line where the surface turns abruptly
void fold_of(const Cloud& c, const std::vector<std::size_t>& moved, double* p99, double* worst)
{
  std::vector<Point> pts;
  for (std::size_t i = 0; i < c.size(); ++i) pts.emplace_back(c.rows[i][0], c.rows[i][1], c.rows[i][2]);
  Knn::Tree tree(pts.begin(), pts.end());
  std::vector<double> jumps;
  for (std::size_t i : moved) {
    const Eigen::Vector3d ni = pca_normal(tree, pts[i], 12);
    Knn search(tree, pts[i], 7);
    double jump = 0.;
    for (const auto& nb : search) {
      const Eigen::Vector3d nj = pca_normal(tree, nb.first, 12);
      jump = std::max(jump, std::acos(std::clamp(std::abs(ni.dot(nj)), 0., 1.)) * 180. / pi);
    }
    jumps.push_back(jump);
  }
  std::sort(jumps.begin(), jumps.end());
  *p99 = jumps.empty() ? 0. : jumps[std::size_t(0.99 * double(jumps.size() - 1))];
  *worst = jumps.empty() ? 0. : jumps.back();
}

int fold(const Args& a)
{
  const Cloud b = read_ply(a.at(0)), c = read_ply(a.at(1));
  if (b.size() != c.size()) throw std::runtime_error("the clouds differ in size");
  std::vector<std::size_t> moved;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.rows[i][0] != c.rows[i][0] || b.rows[i][1] != c.rows[i][1] || b.rows[i][2] != c.rows[i][2]) moved.push_back(i);
  double p99b, wb, p99a, wa;
  fold_of(b, moved, &p99b, &wb);
  fold_of(c, moved, &p99a, &wa);
  std::printf("moved %zu\nfold_p99_before_deg %.2f\nfold_max_before_deg %.2f\nfold_p99_after_deg %.2f\nfold_max_after_deg %.2f\n",
              moved.size(), p99b, wb, p99a, wa);
  return EXIT_SUCCESS;
}

// the cloud coloured by the distance of its point i to point i of a reference cloud, from 0 (dark) to
// --range rho (bright): where noisy node frames shift the enhanced points
int deviation(const Args& a)
{
  const Cloud ref = read_ply(a.at(0)), c = read_ply(a.at(1));
  if (ref.size() != c.size()) throw std::runtime_error("the clouds differ in size");
  const double rho = a.number("spacing", 1.), range = a.number("range", 0.5) * rho;
  std::vector<rv3_tool::Rgb> colors;
  for (std::size_t i = 0; i < c.size(); ++i) {
    double d2 = 0.;
    for (int k = 0; k < 3; ++k) d2 += (c.rows[i][std::size_t(k)] - ref.rows[i][std::size_t(k)]) * (c.rows[i][std::size_t(k)] - ref.rows[i][std::size_t(k)]);
    colors.push_back(rv3_tool::heat_color(std::sqrt(d2) / range));
  }
  draw(c, colors, a, a.at(2), rho);
  return EXIT_SUCCESS;
}

// pictures side by side, left to right, in one PNG (fewer and smaller files for the manual)
int join(const Args& a)
{
  if (a.positional.size() < 3) throw std::runtime_error("join needs two pictures or more and the output");
  rv3_tool::Image all;
  for (std::size_t i = 0; i + 1 < a.positional.size(); ++i) {
    rv3_tool::Image next;
    std::string error;
    if (!rv3_tool::read_png(a.positional[i], next, error)) throw std::runtime_error(error);
    all = i == 0 ? next : rv3_tool::side_by_side(all, next);
  }
  std::string error;
  if (!all.write_png(a.positional.back(), error)) throw std::runtime_error(error);
  return EXIT_SUCCESS;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 2) {
    std::fprintf(stderr, "usage: paper_figure_data surface|band|score|overlay|slide|fold|deviation|join ... (see the file's header)\n");
    return EXIT_FAILURE;
  }
  const std::string step = argv[1];
  try {
    const Args a(argc, argv, 2);
    if (step == "surface") return surface(a);
    if (step == "band") return band(a);
    if (step == "score") return score(a);
    if (step == "overlay") return overlay(a);
    if (step == "slide") return slide(a);
    if (step == "fold") return fold(a);
    if (step == "join") return join(a);
    if (step == "deviation") return deviation(a);
    std::fprintf(stderr, "paper_figure_data: unknown step %s\n", step.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "paper_figure_data %s: %s\n", step.c_str(), e.what());
  }
  return EXIT_FAILURE;
}
