// A minimal outside application: curvature of a sampled sphere through the installed package.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/estimate_mls_curvature.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;

int main()
{
  CGAL::Point_set_3<Point> points;
  points.add_normal_map();
  const int n = 4000;
  const double golden = CGAL_PI * (3. - std::sqrt(5.));
  for (int i = 0; i < n; ++i) {
    const double z = 1. - 2. * (i + 0.5) / n, r = std::sqrt(1. - z * z);
    const Vector normal(r * std::cos(golden * i), r * std::sin(golden * i), z);
    points.insert(CGAL::ORIGIN + normal, normal);  // unit sphere: mean curvature 1
  }
  auto curvature = points.add_property_map<CGAL::Ridge_valley_3::Mls_curvature<Kernel>>("curvature").first;
  CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(points, curvature, points.parameters());
  double mean = 0.;
  for (auto i : points) mean += curvature[i].mean_curvature;
  mean /= n;
  std::cout << "mean curvature of the unit sphere: " << mean << std::endl;
  return std::abs(mean - 1.) < 0.02 ? EXIT_SUCCESS : EXIT_FAILURE;  // 4000 points: rho ~ 0.05
}
