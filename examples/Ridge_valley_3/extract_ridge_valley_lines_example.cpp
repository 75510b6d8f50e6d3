// Feature polylines from feature points that come from elsewhere (here: made by hand, as another
// edge detector would give them). The points sample the three edges of a cube's corner, a few
// points per unit and jittered by a tenth of their spacing; the lines must be three ridges that
// end at one shared junction. Writes them in CGAL's polylines text format.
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
      features.push_back(f);
    }

  // spacing 0 in the points: the function estimates their spacing itself; here it is given
  std::vector<RV::Feature_line<Kernel> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines),
                                   RV::parameters::average_spacing(step));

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
