// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fig. 10 of the paper (make_paper_figures.sh): the rotation optimisation of equations (8)-(9) against
// errors of the feature-line node normals. The program ridge_valley_3 computes the node normals itself
// and cannot make them noisy; this program takes the library's lines and turns each node normal about
// the node tangent by a random angle in [-A, A] before the enhancement, as the noise of a scan would.
//
//   paper_node_normals IN.xyz OUT_DIR [--angle A (degrees, default 15)] [--seed S] [--amplitude D (rho, default 3)]
//
// IN.xyz holds x y z nx ny nz. Runs the package's pipeline (detection, lines, augmented cloud) and the
// CONFORMAL enhancement of amplitude D three times: with the exact node normals (the reference), and with
// the noisy ones with and without rotation optimisation. Writes OUT_DIR/{augmented,reference,rotation_on,
// rotation_off}.ply (ASCII x y z nx ny nz, point i of each being point i of augmented.ply) and prints, per
// run, the RMS and largest distance of its points to the reference's, in rho.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>
#include <CGAL/enhance_features.h>
#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Random.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Point_set_3<Point, Vector> Point_set;
typedef CGAL::Parallel_if_available_tag Concurrency_tag;
namespace RV = CGAL::Ridge_valley_3;
namespace RV_np = CGAL::Ridge_valley_3::parameters;
const double pi = 3.14159265358979323846;

void write(const Point_set& ps, const std::string& file)
{
  std::ofstream out(file);
  out.precision(10);
  out << "ply\nformat ascii 1.0\nelement vertex " << ps.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty double nx\nproperty double ny\n"
         "property double nz\nend_header\n";
  for (Point_set::Index i : ps) out << ps.point(i) << ' ' << ps.normal(i) << '\n';
}

// `v` turned by `angle` radians about the unit axis `t` (Rodrigues)
Vector turned(const Vector& v, const Vector& t, double angle)
{
  return std::cos(angle) * v + std::sin(angle) * CGAL::cross_product(t, v) + (1. - std::cos(angle)) * (t * v) * t;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 3) {
    std::fprintf(stderr, "usage: paper_node_normals IN.xyz OUT_DIR [--angle A] [--seed S] [--amplitude D]\n");
    return EXIT_FAILURE;
  }
  const std::string in_file = argv[1], out_dir = argv[2];
  double angle = 15., amplitude = 3.;
  unsigned seed = 1;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--angle") angle = std::atof(argv[i + 1]);
    else if (a == "--seed") seed = unsigned(std::atoi(argv[i + 1]));
    else if (a == "--amplitude") amplitude = std::atof(argv[i + 1]);
  }
  Point_set ps;
  ps.add_normal_map();
  {
    std::ifstream in(in_file);
    double x, y, z, nx, ny, nz;
    while (in >> x >> y >> z >> nx >> ny >> nz) ps.insert(Point(x, y, z), Vector(nx, ny, nz));
  }
  if (ps.empty()) { std::fprintf(stderr, "no point in %s\n", in_file.c_str()); return EXIT_FAILURE; }
  // rho as the program measures it: the mean distance to the 6 nearest points
  const double rho = CGAL::compute_average_spacing<Concurrency_tag>(ps, 6, CGAL::parameters::point_map(ps.point_map()));
  std::vector<RV::Feature_point<Kernel> > features;
  CGAL::detect_ridge_valley_points<Concurrency_tag>(
    ps, std::back_inserter(features), RV_np::point_map(ps.point_map()).normal_map(ps.normal_map()).average_spacing(rho));
  std::vector<RV::Feature_line<Kernel> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines), RV_np::average_spacing(rho));
  std::size_t nodes = 0;
  for (const auto& l : lines) nodes += l.nodes.size();
  std::printf("points %zu\nspacing %.6g\nfeature_points %zu\nlines %zu\nnodes %zu\n", ps.size(), rho, features.size(),
              lines.size(), nodes);

  // the noisy lines: every node normal turned about its tangent (it stays orthogonal to it); the augmented
  // cloud is built from the exact lines so that the three runs move the same points
  std::vector<RV::Feature_line<Kernel> > noisy = lines;
  CGAL::Random rnd(seed);
  for (auto& l : noisy)
    for (auto& nd : l.nodes) nd.normal = turned(nd.normal, nd.tangent, rnd.get_double(-angle, angle) * pi / 180.);
  RV::augment_point_set(ps, lines);
  write(ps, out_dir + "/augmented.ply");

  auto run = [&](const std::vector<RV::Feature_line<Kernel> >& ls, bool rotation) {
    Point_set copy = ps;
    const RV::Enhancement_result<Kernel> r = CGAL::enhance_features<Concurrency_tag>(
      copy, ls, RV_np::point_map(copy.point_map()).normal_map(copy.normal_map()).average_spacing(rho)
                  .enhancement_mode(RV::Enhancement_mode::CONFORMAL).enhancement_amplitude(amplitude * rho)
                  .rotation_optimization(rotation));
    if (!r.success()) std::fprintf(stderr, "enhance_features(): %s\n", r.message.c_str());
    return copy;
  };
  const Point_set reference = run(lines, true);
  write(reference, out_dir + "/reference.ply");
  const char* names[2] = {"rotation_on", "rotation_off"};
  for (int k = 0; k < 2; ++k) {
    const Point_set e = run(noisy, k == 0);
    write(e, out_dir + "/" + names[k] + ".ply");
    double sq = 0., worst = 0.;
    std::size_t moved = 0;
    for (Point_set::Index i : e) {
      if (reference.point(i) == ps.point(i) && e.point(i) == ps.point(i)) continue;  // outside every region
      const double d = std::sqrt(CGAL::squared_distance(e.point(i), reference.point(i)));
      sq += d * d;
      worst = (std::max)(worst, d);
      ++moved;
    }
    std::printf("%s_moved %zu\n%s_rms_to_reference_rho %.4f\n%s_max_to_reference_rho %.4f\n", names[k], moved, names[k],
                moved ? std::sqrt(sq / double(moved)) / rho : 0., names[k], worst / rho);
  }
  return EXIT_SUCCESS;
}
