// The splat size of the pictures from a density measure that holds under anisotropy. rho, the mean
// distance to the nearest points, measures a scan-line cloud along its lines only, and splats of that
// size leave the gaps between the lines open. The package's coverage radius (the radius within which a
// point's neighbours fill the 8 sectors of its plane, internal/Input/Point_cloud.h) is about the gap
// there; where it exceeds the package's isotropy bound, the splats bridge half of it.

#ifndef RV3_TOOL_SPLAT_SPACING_H
#define RV3_TOOL_SPLAT_SPACING_H

#include <rv3_tool/png_renderer.h>

#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <vector>

namespace rv3_tool {

/// the median coverage radius of `positions` (CGAL::Ridge_valley_3::internal::median_coverage_radius())
inline double median_coverage_radius(const std::vector<Vec3>& positions)
{
  namespace RVI = CGAL::Ridge_valley_3::internal;
  if (positions.size() < 9) return 0.;
  RVI::Point_cloud cloud;
  cloud.points.reserve(positions.size());
  for (const Vec3& p : positions) cloud.points.emplace_back(p[0], p[1], p[2]);
  cloud.query.reset(new RVI::Neighbor_query(cloud.points, RVI::Coincident_points::ONCE, false));
  return RVI::median_coverage_radius<CGAL::Sequential_tag>(cloud);
}

/// the splat radius for a cloud of spacing `rho`: 0.75 rho, or half the median coverage radius on an
/// anisotropic cloud (coverage radius beyond isotropic_coverage_bound rho)
inline double splat_radius_of(const std::vector<Vec3>& positions, double rho)
{
  const double coverage = median_coverage_radius(positions);
  if (coverage > CGAL::Ridge_valley_3::internal::isotropic_coverage_bound * rho) return (std::max)(0.75 * rho, 0.5 * coverage);
  return 0.75 * rho;
}

} // namespace rv3_tool

#endif // RV3_TOOL_SPLAT_SPACING_H
