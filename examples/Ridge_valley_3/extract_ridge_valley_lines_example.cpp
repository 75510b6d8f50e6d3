// Feature polylines from feature points that come from elsewhere (here: made by hand, as another
// edge detector would give them). The points sample the three edges of a cube's corner, a few
// points per unit and jittered by a tenth of their spacing, and a faint crease that crosses the x
// edge (as the creases between the facets of a tessellated part do), which cuts that edge in two.
// The significance rule drops the crease and joins the edge again: the lines must be three ridges
// that end at one shared junction. Writes them in CGAL's polylines text format.
// Usage: extract_ridge_valley_lines_example [lines.polylines.txt]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Random.h>
#include <CGAL/extract_ridge_valley_lines.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
namespace RV = CGAL::Ridge_valley_3;

int main(int argc, char** argv)
{
  const std::string lines_file = argc > 1 ? argv[1] : "cube_corner_lines.polylines.txt";

  // the corner (0,0,0) of the cube [0,10]^3 and its edges along x, y and z, one point every 0.5
  const double step = 0.5;
  const Vector axis[3] = {Vector(1, 0, 0), Vector(0, 1, 0), Vector(0, 0, 1)};
  CGAL::Random random(1);
  std::vector<RV::Feature_point<Kernel> > features;
  for (int e = 0; e < 3; ++e)
    for (double t = step; t <= 8.; t += step) {
      RV::Feature_point<Kernel> f;
      const Vector jitter(random.get_double(-0.05, 0.05), random.get_double(-0.05, 0.05), random.get_double(-0.05, 0.05));
      f.position = CGAL::ORIGIN + t * axis[e] + jitter;
      // the normal halfway between the two faces that meet at the edge, pointing out of the cube
      const Vector n = -(axis[(e + 1) % 3] + axis[(e + 2) % 3]);
      f.normal = n / std::sqrt(n.squared_length());
      f.tangent = axis[e];
      f.type = RV::Feature_type::RIDGE;  // convex edge
      // the normals of its two faces: -(n x t) is on the side of the face of normal -axis[e + 2]
      f.side_normals = {{-axis[(e + 2) % 3], -axis[(e + 1) % 3]}};
      features.push_back(f);
    }
  // the faint crease: a ridge across the x edge at x = 4, in the face z = 0, whose sides are 10 degrees apart
  for (double t = -3.; t <= 3.; t += step) {
    RV::Feature_point<Kernel> f;
    f.position = Point(4., t < 0. ? 0. : t, t < 0. ? -t : 0.);  // along the face y = 0, then the face z = 0
    f.normal = t < 0. ? Vector(0, -1, 0) : Vector(0, 0, -1);
    f.tangent = t < 0. ? Vector(0, 0, -1) : Vector(0, 1, 0);
    const Vector across = CGAL::cross_product(f.normal, f.tangent), n = f.normal;
    const double h = 5. * CGAL_PI / 180.;
    f.side_normals = {{std::cos(h) * n - std::sin(h) * across, std::cos(h) * n + std::sin(h) * across}};
    f.type = RV::Feature_type::RIDGE;
    features.push_back(f);
  }

  // spacing 0 in the points: the function estimates their spacing itself; here it is given
  std::vector<RV::Feature_line<Kernel> > all;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(all), RV::parameters::average_spacing(step));

  // which lines matter: crease angles of at least half those of the most pronounced lines (automatic
  // thresholds); the kept pieces of the edge that the dropped crease had cut are joined again
  const RV::Line_significance_thresholds significance = RV::line_significance_thresholds(all);
  std::vector<RV::Feature_line<Kernel> > lines, dropped;
  RV::select_significant_lines(all, significance, std::back_inserter(lines), std::back_inserter(dropped));
  std::cout << all.size() << " lines extracted; the significance rule (crease angle >= " << significance.crease_angle
            << " degrees) drops " << dropped.size() << ", and the others make " << lines.size() << " lines:" << std::endl;

  std::ofstream out(lines_file);
  out.precision(10);
  std::size_t at_junction = 0;
  for (const RV::Feature_line<Kernel>& line : lines) {
    out << line.nodes.size();
    for (const RV::Feature_line_node<Kernel>& node : line.nodes) out << " " << node.position;
    out << "\n";
    const bool joined = line.start_junction != RV::Feature_line<Kernel>::no_junction ||
                        line.end_junction != RV::Feature_line<Kernel>::no_junction;
    at_junction += joined;
    std::cout << "  line of " << line.nodes.size() << " nodes, from " << line.nodes.front().position << " to "
              << line.nodes.back().position << ", length " << line.nodes.back().arc_length
              << (joined ? ", at a junction" : "") << std::endl;
  }
  std::cout << features.size() << " feature points: " << lines.size() << " lines, " << at_junction
            << " of them at a junction; written to " << lines_file << std::endl;
  if (!out) {
    std::cerr << "Error: cannot write " << lines_file << std::endl;
    return EXIT_FAILURE;
  }
  return lines.size() == 3 && at_junction == 3 ? EXIT_SUCCESS : EXIT_FAILURE;
}
