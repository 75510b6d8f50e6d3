// The augmented cloud P' = P u Pf: feature points inserted into a CGAL::Point_set_3, flagged so that
// later steps tell them from the scan. In a PLY file the int property "feature_type" (non-zero for the
// inserted points) marks them for MeshLab / CloudCompare: CGAL's PLY writer leaves bool properties
// such as "is_feature" out.
// The cloud is a roof, two planes z = 1 - |x| / 2 sampled on a grid that misses the crest x = 0;
// the feature points lie on the crest, as a detector would place them (here: made by hand).
// Usage: augment_point_set_example [augmented.ply]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Point_set_3<Point> Point_set;
namespace RV = CGAL::Ridge_valley_3;

int main(int argc, char** argv)
{
  const std::string output = argc > 1 ? argv[1] : "roof_augmented.ply";

  // the scan: grid step 0.1 in x and y, offset by half a step in x so that no point is on the crest
  Point_set points;
  points.add_normal_map();
  const double step = 0.1;
  for (int i = -10; i < 10; ++i)
    for (int j = 0; j <= 20; ++j) {
      const double x = (i + 0.5) * step, y = j * step;
      const Vector n(x > 0 ? 0.5 : -0.5, 0., 1.);
      points.insert(Point(x, y, 1. - std::abs(x) / 2.), n / std::sqrt(n.squared_length()));
    }
  const std::size_t scan_size = points.size();

  // feature points on the crest, one per grid row
  std::vector<RV::Feature_point<Kernel> > features;
  for (int j = 0; j <= 20; ++j) {
    RV::Feature_point<Kernel> f;
    f.position = Point(0., j * step, 1.);
    f.normal = Vector(0., 0., 1.);
    f.tangent = Vector(0., 1., 0.);
    f.type = RV::Feature_type::RIDGE;
    features.push_back(f);
  }

  const std::size_t inserted = RV::augment_point_set(points, features);

  // the flags are ordinary properties of the point set
  // (CGAL 5.5: property_map() returns the map and whether it exists)
  const auto is_feature = points.property_map<bool>("is_feature");
  const auto type = points.property_map<int>("feature_type");
  if (!is_feature.second || !type.second) {
    std::cerr << "Error: the flags are missing" << std::endl;
    return EXIT_FAILURE;
  }
  std::size_t flagged = 0, ridges = 0;
  for (Point_set::Index i : points) {
    flagged += is_feature.first[i];
    ridges += type.first[i] == 1;
  }
  std::cout << scan_size << " scan points + " << inserted << " feature points = " << points.size()
            << " points; flagged as features: " << flagged << ", of type ridge: " << ridges << std::endl;

  if (!CGAL::IO::write_point_set(output, points, CGAL::parameters::stream_precision(10))) {
    std::cerr << "Error: cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "written to " << output << " (property feature_type)" << std::endl;
  return flagged == features.size() && ridges == features.size() ? EXIT_SUCCESS : EXIT_FAILURE;
}
