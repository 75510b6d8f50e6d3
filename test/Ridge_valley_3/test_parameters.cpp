// Named parameters: every package parameter chained with CGAL's point_map / normal_map / callback
// in both orders, combine() with a pack built by CGAL, and the same packs accepted by CGAL's own
// functions (which ignore the package's tags).

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/Ridge_valley_3/parameters.h>

#include "test_utils.h"

#include <functional>

namespace RV = CGAL::Ridge_valley_3;
namespace RV_np = CGAL::Ridge_valley_3::parameters;
typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Point_set_3<K::Point_3> Point_set;

using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::is_default_parameter;

// Reads back every value; the expected values are the ones the chains below set.
template <typename NP>
bool read_back(const NP& np, bool expect_cgal_maps, bool expect_geom_traits)
{
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::epd_threshold), 0.) == 0.25);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::normal_radius), 0.) == 6.);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::gaussian_width), 0.) == 1.5);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::average_spacing), 0.) == 0.5);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::neighbor_screening), true) == false);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::enhancement_amplitude), 0.) == 2.);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::position_weight), 0.) == 0.3);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::enhancement_mode), RV::Enhancement_mode::CONFORMAL) ==
        RV::Enhancement_mode::CAD);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::number_of_scales), 0u) == 3u);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::enhance_radius), 0.) == 4.);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::maintain_radius), 0.) == 7.);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::adaptive_regions), false) == true);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::rotation_optimization), true) == false);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::enhancement_parameterization),
                         RV::Enhancement_parameterization::Z_ONLY) == RV::Enhancement_parameterization::FREE_3D);
  CHECK(choose_parameter(get_parameter(np, CGAL::internal_np::neighbor_radius), 0.) == 3.);
  CHECK((!is_default_parameter<NP, CGAL::internal_np::callback_t>::value));
  if (expect_cgal_maps) {
    CHECK((!is_default_parameter<NP, CGAL::internal_np::point_t>::value));
    CHECK((!is_default_parameter<NP, CGAL::internal_np::normal_t>::value));
  }
  // only Point_set_3::parameters() adds a geom_traits
  CHECK((is_default_parameter<NP, CGAL::internal_np::geom_traits_t>::value) == !expect_geom_traits);
  return true;
}

bool test_chains()
{
  Point_set ps;
  ps.add_normal_map();
  const std::function<bool(double)> cb = [](double) { return true; };
  // package names first, then CGAL's
  CHECK(read_back(RV_np::epd_threshold(0.25).normal_radius(6.).gaussian_width(1.5).average_spacing(0.5)
                    .neighbor_screening(false).enhancement_amplitude(2.).position_weight(0.3)
                    .enhancement_mode(RV::Enhancement_mode::CAD)
                    .number_of_scales(3u).enhance_radius(4.).maintain_radius(7.).adaptive_regions(true)
                    .rotation_optimization(false).enhancement_parameterization(RV::Enhancement_parameterization::FREE_3D)
                    .point_map(ps.point_map()).normal_map(ps.normal_map()).callback(cb).neighbor_radius(3.),
                  true, false));
  // CGAL's names first, then the package's
  CHECK(read_back(RV_np::point_map(ps.point_map()).normal_map(ps.normal_map()).callback(cb).neighbor_radius(3.)
                    .epd_threshold(0.25).normal_radius(6.).gaussian_width(1.5).average_spacing(0.5)
                    .neighbor_screening(false).enhancement_amplitude(2.).position_weight(0.3)
                    .enhancement_mode(RV::Enhancement_mode::CAD)
                    .number_of_scales(3u).enhance_radius(4.).maintain_radius(7.).adaptive_regions(true)
                    .rotation_optimization(false).enhancement_parameterization(RV::Enhancement_parameterization::FREE_3D),
                  true, false));
  // a pack built by CGAL, combined with package parameters
  CHECK(read_back(RV_np::combine(ps.parameters().callback(cb).neighbor_radius(3.),
                                 RV_np::epd_threshold(0.25).normal_radius(6.).gaussian_width(1.5)
                                   .average_spacing(0.5).neighbor_screening(false).enhancement_amplitude(2.)
                                   .position_weight(0.3).enhancement_mode(RV::Enhancement_mode::CAD)
                                   .number_of_scales(3u).enhance_radius(4.).maintain_radius(7.).adaptive_regions(true)
                                   .rotation_optimization(false)
                                   .enhancement_parameterization(RV::Enhancement_parameterization::FREE_3D)),
                  true, true));
  // in combine(), the second pack wins
  auto both = RV_np::combine(RV_np::epd_threshold(1.), RV_np::epd_threshold(2.));
  CHECK(choose_parameter(get_parameter(both, RV::internal_np::epd_threshold), 0.) == 2.);
  // defaults stay defaults
  CHECK((is_default_parameter<decltype(RV_np::default_values()), RV::internal_np::epd_threshold_t>::value));
  return true;
}

// CGAL's own functions accept the package's packs and ignore its tags.
bool test_cgal_accepts_packs()
{
  Point_set ps;
  for (int i = 0; i < 100; ++i) ps.insert(K::Point_3(i % 10, i / 10, 0.));
  const double a = CGAL::compute_average_spacing<CGAL::Sequential_tag>(ps, 4, ps.parameters());
  const double b = CGAL::compute_average_spacing<CGAL::Sequential_tag>(
    ps, 4, RV_np::epd_threshold(0.1).point_map(ps.point_map()).enhancement_mode(RV::Enhancement_mode::SHARPEN));
  const double c = CGAL::compute_average_spacing<CGAL::Sequential_tag>(
    ps, 4, RV_np::combine(ps.parameters(), RV_np::epd_threshold(0.1)));
  CHECK(a == b && b == c);
  // unit grid; CGAL divides the distances to the k = 4 nearest other points by k + 1:
  // (1 + 1 + 1 + 1) / 5 inside, more at the border
  CHECK(a >= 0.8 && a < 1.);
  return true;
}

int main()
{
  bool ok = true;
  ok = test::report("parameter chains", test_chains()) && ok;
  ok = test::report("CGAL functions accept the packs", test_cgal_accepts_packs()) && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
