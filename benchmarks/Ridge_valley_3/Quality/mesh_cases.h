// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The detection quality cases of CGAL's CAD meshes (mesh:NAME, scan_mesh:NAME of bench_detection_quality,
// and the blurred-mesh case of test_detect_ridge_valley_points): a random or scan-line sample of the
// mesh blurred by a Gaussian, with the crest lines of the blurred surface as truth. Plain geometry and
// CGAL's kd-tree / AABB tree only (rv3_samples), never the package.

#ifndef RIDGE_VALLEY_3_MESH_CASES_H
#define RIDGE_VALLEY_3_MESH_CASES_H

#include "detection_quality.h"

#include <rv3_samples/blurred_surface.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace quality {

// the sharp edges of `mesh` themselves, sampled every `step`: the truth of the unblurred mesh
inline std::vector<rv3_samples::Crest_line> sharp_edge_lines(const rv3_samples::Reference_mesh& mesh, double step)
{
  std::vector<rv3_samples::Crest_line> out;
  for (const rv3_samples::Sharp_edge& e : mesh.sharp_edges()) {
    rv3_samples::Crest_line line;
    line.ridge = e.convex;
    line.chain = e.chain;
    double len2 = 0.;
    for (int k = 0; k < 3; ++k) len2 += (e.pb[k] - e.pa[k]) * (e.pb[k] - e.pa[k]);
    const int m = (std::max)(1, int(std::ceil(std::sqrt(len2) / step)));
    for (int i = 0; i <= m; ++i) {
      const double t = double(i) / m;
      rv3_samples::Vec3 x;
      for (int k = 0; k < 3; ++k) x[k] = (1. - t) * e.pa[k] + t * e.pb[k];
      line.points.push_back(x);
    }
    out.push_back(line);
  }
  return out;
}

// A CAD mesh of CGAL's data set (DATA_DIR/NAME.off), sampled with N area-uniform random
// points and blurred by a Gaussian of `blur` rho over its surface (rv3_samples/blurred_surface.h): the
// samples carry the exact normals of the blurred surface; the true lines are the images of the
// mesh's sharp edges (dihedral angle above 30 degrees), ridges where convex. `blur` 0: the samples stay on
// the mesh with its face normals, and the truth is the sharp edges themselves.
// scan_gap > 0: a scan-line cloud of about N points instead, planes scan_gap rho_even apart
// (rv3_samples::scan_line_blurred_sample(); rho_even = sqrt(area / N), the scores' tolerance)
inline Case mesh_case(const std::string& data_dir, const std::string& name, std::size_t N, double blur, unsigned int seed,
                      double scan_gap = 0.)
{
  const rv3_samples::Reference_mesh mesh(data_dir + "/" + name + ".off");
  const rv3_samples::Random_blurred_sample sample = scan_gap > 0.
    ? rv3_samples::scan_line_blurred_sample(mesh, N, scan_gap, blur, seed) : rv3_samples::random_blurred_sample(mesh, N, blur, seed);
  const double rho = sample.spacing;
  Case c;
  c.name = name + "_blur" + std::to_string(blur).substr(0, 3);
  // rho: the blurred samples' mean distance to their 6 nearest; a scan-line cloud's is rho_even
  if (scan_gap > 0.) c.name += "_scan" + std::to_string(scan_gap).substr(0, 3);
  c.rho = scan_gap > 0. ? rho : rv3_samples::mean_spacing(sample.points);
  for (std::size_t i = 0; i < sample.points.size(); ++i) {
    bench::Sample x;
    for (int k = 0; k < 3; ++k) { x.p[k] = sample.points[i][std::size_t(k)]; x.n[k] = sample.normals[i][std::size_t(k)]; }
    x.H = std::numeric_limits<double>::quiet_NaN();  // not known
    c.samples.push_back(x);
  }
  // the samples of parts thinner than about 1.35 sigma have no blurred surface to go to: left out
  if (sample.left_out > 0)
    std::printf("# %zu of %zu samples did not reach the blurred surface (left out)\n", sample.left_out,
                sample.left_out + sample.points.size());
  std::vector<rv3_samples::Vec3> no_crest;
  const std::vector<rv3_samples::Crest_line> crests =
    blur > 0. ? rv3_samples::blurred_crest_lines(mesh, *sample.blur, rho, &no_crest) : sharp_edge_lines(mesh, rho);
  if (!no_crest.empty())
    std::printf("# %zu samples of the sharp edges have no crest on the blurred surface (not scored around)\n", no_crest.size());
  for (const rv3_samples::Vec3& q : no_crest) c.ignore.push_back(Line{{P3{q[0], q[1], q[2]}}});
  for (const rv3_samples::Crest_line& l : crests) {
    Line line;
    for (const rv3_samples::Vec3& p : l.points) line.pts.push_back(P3{p[0], p[1], p[2]});
    line.type = l.ridge ? RIDGE : VALLEY;
    line.chain = int(l.chain);
    c.lines.push_back(line);
  }
  const rv3_samples::Reference_mesh creases(data_dir + "/" + name + ".off", 4.);
  for (const rv3_samples::Sharp_edge& e : creases.sharp_edges()) {
    if (e.angle >= 30.) continue;
    Line line;
    line.pts = {P3{e.pa[0], e.pa[1], e.pa[2]}, P3{e.pb[0], e.pb[1], e.pb[2]}};
    c.ignore.push_back(line);
  }
  c.ignore_radius = (blur + 1.) * rho;
  for (const rv3_samples::Vec3& q : mesh.corners()) c.corners.push_back(P3{q[0], q[1], q[2]});
  c.corner_radius = (2. * blur + 1.) * rho;
  c.open = false;
  c.from_mesh = true;
  c.blur = blur;
  return c;
}

} // namespace quality

#endif // RIDGE_VALLEY_3_MESH_CASES_H
