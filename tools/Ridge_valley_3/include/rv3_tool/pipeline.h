// The steps of ridge_valley_3 on one Point_set_3: normals, curvature, detection, lines, augmented
// cloud, enhancement. Each step prints what it used and found, and records it in the summary.

#ifndef RV3_TOOL_PIPELINE_H
#define RV3_TOOL_PIPELINE_H

#include <rv3_tool/files.h>
#include <rv3_tool/json_writer.h>
#include <rv3_tool/options.h>
#include <rv3_tool/point_records.h>
#include <rv3_tool/progress_bar.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/estimate_mls_curvature.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>
#include <CGAL/enhance_features.h>
#include <CGAL/segment_by_feature_lines.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace rv3_tool {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Point_set_3<Point> Point_set;
typedef CGAL::Parallel_if_available_tag Concurrency_tag;
namespace RV = CGAL::Ridge_valley_3;

/// a step that ran but failed (enhancement status other than success): exit code 1
struct Processing_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// What the steps produce, kept for the outputs and the pictures.
struct Results
{
  Point_set input;           // the cloud as read, with normals (estimated if absent)
  bool normals_estimated = false;
  double rho = 0.;           // average spacing used by every step
  std::vector<Point_curvature_values> curvature;      // per input point
  std::vector<RV::Fit_status> status;                 // per input point, the curvature fit's outcome
  std::size_t stray_points = 0;  // points every function left out (Fit_status::STRAY_POINT)
  std::vector<double> epd;                            // per input point, +inf without a peak
  std::vector<RV::Feature_point<Kernel> > features;
  std::vector<RV::Feature_line<Kernel> > lines;          // the lines kept by the significance rule
  std::vector<RV::Feature_line<Kernel> > dropped_lines;  // the lines it dropped
  Point_set augmented;       // P' = P u Pf (line nodes inserted)
  Point_set twofold;         // with --twofold-normals: P' with each node twice, with its side normals
  Point_set enhanced;        // with --render: the augmented cloud after enhancement
  // without --render the augmented cloud itself is enhanced: Point_set_3 has no move assignment, and
  // a copy would hold the cloud twice through the enhancement
  bool enhanced_in_place = false;
  bool has_enhanced = false;
  const Point_set& enhanced_cloud() const { return enhanced_in_place ? augmented : enhanced; }
  std::vector<std::size_t> patch;  // per input point, its patch (segment step)
  std::size_t patches = 0;
};

/// the patch of each point of the input, by its index
struct Patch_map
{
  typedef Point_set::Index key_type;
  typedef std::size_t value_type;
  typedef std::size_t reference;
  typedef boost::writable_property_map_tag category;
  std::vector<std::size_t>* patch;
  friend void put(const Patch_map& m, const key_type& i, std::size_t p) { (*m.patch)[std::size_t(i)] = p; }
};

class Pipeline
{
public:
  Pipeline(const Options& o, Json_writer& summary) : o_(o), json_(summary) {}

  /// the message stream: standard output unless --quiet
  std::ostream& say() { return o_.quiet ? null_ : std::cout; }

  void prepare(Results& r)
  {
    json_.begin("input");
    json_.value("file", o_.input);
    json_.value("points", r.input.size());
    json_.value("normals", r.input.has_normal_map() ? "given" : "estimated");
    json_.end();
    say() << "read " << r.input.size() << " points from " << o_.input
          << (r.input.has_normal_map() ? " (with normals)" : " (no normals)") << "\n";

    // all points at one place: no surface, said plainly (the package itself copes: it would report
    // degenerate fits and a spacing of 0)
    const CGAL::Bbox_3 box = CGAL::bbox_3(r.input.points().begin(), r.input.points().end());
    if (r.input.size() > 1 && box.xmin() == box.xmax() && box.ymin() == box.ymax() && box.zmin() == box.zmax())
      throw Input_error("all points of '" + o_.input + "' coincide: no surface");
    r.rho = o_.spacing.set && !o_.spacing.in_rho ? o_.spacing.value : 0.;
    if (r.rho == 0.) {
      if (o_.spacing.set) throw Usage_error("option --spacing: give an absolute length (rho is what it defines)");
      Progress_bar bar("average spacing", o_.quiet);
      r.rho = r.input.size() > 1 ? package_spacing(r.input) : 1.;
      timing("spacing", bar.finish());
    }
    if (!(r.rho > 0.) || !std::isfinite(r.rho))
      throw Input_error("all points of '" + o_.input + "' coincide: no average spacing (give --spacing)");
    radius_ = o_.radius.set ? o_.radius.resolve(r.rho) : 3. * r.rho;

  }

  /// the curvature estimator of --curvature-estimator, else the default of the criterion
  RV::Curvature_estimator curvature_estimator() const
  {
    if (o_.curvature_estimator == "mls" || (o_.curvature_estimator.empty() && o_.paper_criterion))
      return RV::Curvature_estimator::IMPLICIT_MLS;
    return RV::Curvature_estimator::SLOPE_FIT;
  }

  /// the named parameters shared by curvature and detection (lengths resolved against rho)
  template <typename Extra>
  auto curvature_parameters(const Results& r, const Extra& extra) const
  {
    return RV::parameters::combine(
      RV::parameters::combine(r.input.parameters(),
                              RV::parameters::average_spacing(r.rho)
                                .curvature_estimator(curvature_estimator())
                                // 0 unless --radius: the package's default, which detection widens on noisy input
                                .neighbor_radius(o_.radius.resolve(r.rho))
                                .gaussian_width(o_.gaussian_width.resolve(r.rho))
                                .normal_radius(o_.normal_radius.resolve(r.rho))),
      extra);
  }

  void record_curvature_parameters(const Results& r)
  {
    const double h = o_.gaussian_width.set ? o_.gaussian_width.resolve(r.rho) : radius_ / 3.;
    json_.begin("parameters");
    json_.value("average_spacing", r.rho);
    json_.value("neighbor_radius", radius_);
    json_.value("gaussian_width", h);
    json_.value("curvature_estimator",
                curvature_estimator() == RV::Curvature_estimator::IMPLICIT_MLS ? "implicit_mls" : "slope_fit");
    say() << "parameters: rho = " << r.rho << ", r = " << radius_ << " (" << radius_ / r.rho << " rho), h = " << h;
  }

  void curvature(Results& r)
  {
    record_curvature_parameters(r);
    json_.end();
    say() << "\n";
    std::vector<Vector> normals;
    const Curvature_write_map<Point_set, Kernel> map = curvature_records(r, normals);
    const Index_write_map<Point_set, RV::Fit_status> status{&r.status};
    Progress_bar bar("MLS curvature", o_.quiet);
    CGAL::estimate_mls_curvature<Concurrency_tag>(
      r.input, map, curvature_parameters(r, RV::parameters::callback(bar.callback()).fit_status_map(status)));
    timing("curvature", bar.finish());
    collect(r, normals);
  }

  void detect(Results& r)
  {
    const double tau = o_.epd_threshold.set ? o_.epd_threshold.resolve(r.rho) : r.rho;
    record_curvature_parameters(r);
    json_.value("epd_threshold", tau);
    json_.value("number_of_scales", o_.scales);
    json_.value("neighbor_screening", o_.screening);
    json_.value("detection_criterion", o_.paper_criterion ? "paper" : "default");
    json_.value("radius_adapts_to_noise", !o_.paper_criterion && !o_.radius.set && !o_.gaussian_width.set);
    json_.end();
    if (!o_.paper_criterion && !o_.radius.set && !o_.gaussian_width.set) say() << " (up to 7 rho on noisy input)";
    if (o_.paper_criterion) say() << ", the paper's criterion";
    say() << ", tau = " << tau << ", scales = " << (o_.scales == 0 ? std::string("auto") : std::to_string(o_.scales))
          << ", screening " << (o_.screening ? "on" : "off") << "\n";

    std::vector<Vector> normals;
    const Curvature_write_map<Point_set, Kernel> curvature_map = curvature_records(r, normals);
    r.epd.assign(r.input.size(), 0.);
    const Index_write_map<Point_set, double> epd_map{&r.epd};
    const Index_write_map<Point_set, RV::Fit_status> status{&r.status};
    Progress_bar bar("ridge/valley points", o_.quiet);
    CGAL::detect_ridge_valley_points<Concurrency_tag>(
      r.input, std::back_inserter(r.features),
      curvature_parameters(r, RV::parameters::epd_threshold(tau)
                                .number_of_scales(o_.scales)
                                .neighbor_screening(o_.screening)
                                .detection_criterion(o_.paper_criterion ? RV::Detection_criterion::PAPER
                                                                        : RV::Detection_criterion::DEFAULT)
                                .curvature_map(curvature_map)
                                .epd_map(epd_map)
                                .fit_status_map(status)
                                .callback(bar.callback())));
    timing("detection", bar.finish());
    collect(r, normals);

    std::size_t ridges = 0;
    for (const auto& f : r.features) ridges += f.type == RV::Feature_type::RIDGE;
    json_.begin("detection");
    json_.value("feature_points", r.features.size());
    json_.value("ridge_points", ridges);
    json_.value("valley_points", r.features.size() - ridges);
    json_.end();
    say() << r.features.size() << " feature points (" << ridges << " ridge, " << r.features.size() - ridges
          << " valley)\n";
  }

  void lines(Results& r)
  {
    Progress_bar bar("feature lines", o_.quiet);
    // "rho" in the line flags is the cloud's spacing printed above; unset lengths keep the package's
    // defaults (which follow the spacing of the scales that found the points)
    const double rho_lines = r.rho;
    std::vector<RV::Feature_line<Kernel> > all;  // every line; the significance rule below splits them
    CGAL::extract_ridge_valley_lines(
      r.features, std::back_inserter(all),
      RV::parameters::maximum_link_length(o_.max_link.resolve(rho_lines))
        .minimum_spur_length(o_.min_spur.resolve(rho_lines))
        .minimum_line_length(o_.min_line.resolve(rho_lines))
        .merge_distance(o_.merge_distance.resolve(rho_lines)));
    const RV::Line_significance_thresholds thresholds = RV::line_significance_thresholds(
      all, RV::parameters::minimum_line_crease_angle(o_.min_line_angle).minimum_line_contrast(o_.min_line_contrast));
    RV::select_significant_lines(all, thresholds, std::back_inserter(r.lines), std::back_inserter(r.dropped_lines));
    timing("lines", bar.finish());
    const std::size_t inserted = augment(r);
    if (o_.twofold_normals) {  // written instead of r.augmented; the enhancement wants one point per position
      r.twofold = r.input;
      RV::augment_point_set(r.twofold, r.lines, RV::parameters::twofold_normals(true));
    }

    std::size_t ridge_lines = 0, nodes = 0;
    double length = 0.;
    for (const auto& l : r.lines) {
      ridge_lines += l.type == RV::Feature_type::RIDGE;
      nodes += l.nodes.size();
      length += CGAL::to_double(l.length);
    }
    json_.begin("lines");
    json_.value("lines", r.lines.size());
    json_.value("ridge_lines", ridge_lines);
    json_.value("valley_lines", r.lines.size() - ridge_lines);
    json_.value("nodes", nodes);
    json_.value("total_length", length);
    json_.value("augmented_points", r.augmented.size());
    if (o_.twofold_normals) json_.value("twofold_augmented_points", r.twofold.size());
    const std::string measures = line_measures(r.lines);
    const std::string significance = report_significance(r, thresholds, all.size());
    json_.end();
    say() << r.lines.size() << " feature lines (" << ridge_lines << " ridge, " << r.lines.size() - ridge_lines
          << " valley), " << nodes << " nodes, total length " << length << "; augmented cloud "
          << r.augmented.size() << " points (" << inserted << " inserted)\n";
    say() << significance << "\n";
    if (!r.lines.empty()) say() << measures << "\n";
  }

  // the summary's "significance" object (in the current one): the thresholds, how many of the `lines`
  // extracted they kept and how many each one dropped, how many lines the kept ones make once joined
  // where dropped lines had cut them; and the same as a line of text
  std::string report_significance(const Results& r, const RV::Line_significance_thresholds& t, std::size_t lines)
  {
    const std::size_t kept = lines - r.dropped_lines.size();
    std::size_t by_angle = 0, by_contrast = 0;
    for (const auto& l : r.dropped_lines) {
      const double angle = RV::crease_angle(l), contrast = CGAL::to_double(l.contrast);
      by_angle += angle >= 0. && angle < t.crease_angle;
      by_contrast += contrast > 0. && contrast < t.contrast;
    }
    const bool auto_angle = o_.min_line_angle < 0., auto_contrast = o_.min_line_contrast < 0.;
    json_.begin("significance");
    json_.value("minimum_crease_angle", t.crease_angle);
    json_.value("crease_angle_rule", auto_angle ? "auto" : "given");
    json_.value("minimum_contrast", t.contrast);
    json_.value("contrast_rule", auto_contrast ? "auto" : "given");
    json_.value("kept", kept);
    json_.value("kept_joined_into", r.lines.size());
    json_.value("dropped", r.dropped_lines.size());
    json_.value("dropped_below_crease_angle", by_angle);
    json_.value("dropped_below_contrast", by_contrast);
    json_.end();
    std::ostringstream text;
    text << "significance: kept " << kept << " of " << lines
         << " lines (crease angle >= " << t.crease_angle << " degrees" << (auto_angle ? " (auto)" : "")
         << ", contrast >= " << t.contrast << (auto_contrast ? " (auto)" : "") << "), " << r.lines.size()
         << " once the pieces that dropped lines or gaps had cut are joined; dropped " << r.dropped_lines.size() << " (" << by_angle
         << " below the angle, " << by_contrast << " below the contrast; a line may fail both)";
    return text.str();
  }

  // min / median / max over the lines of each measure: the summary's "measures" object (in the current
  // one), and the same as a line of text
  std::string line_measures(const std::vector<RV::Feature_line<Kernel> >& lines)
  {
    if (lines.empty()) return std::string();
    typedef double (*Measure)(const RV::Feature_line<Kernel>&);
    const std::pair<const char*, Measure> measures[6] = {
      {"length", [](const RV::Feature_line<Kernel>& l) { return CGAL::to_double(l.length); }},
      {"strength", [](const RV::Feature_line<Kernel>& l) { return CGAL::to_double(l.strength); }},
      {"sharpness", [](const RV::Feature_line<Kernel>& l) { return CGAL::to_double(l.sharpness); }},
      {"width", [](const RV::Feature_line<Kernel>& l) { return CGAL::to_double(l.width); }},
      {"contrast", [](const RV::Feature_line<Kernel>& l) { return CGAL::to_double(l.contrast); }},
      {"crease_angle", [](const RV::Feature_line<Kernel>& l) { return RV::crease_angle(l); }}};
    std::ostringstream text;
    text << "line measures (min / median / max):";
    json_.begin("measures");
    for (const auto& m : measures) {
      std::vector<double> v;
      for (const auto& l : lines) v.push_back(m.second(l));
      std::sort(v.begin(), v.end());
      const double median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
      json_.begin(m.first);
      json_.value("min", v.front());
      json_.value("median", median);
      json_.value("max", v.back());
      json_.end();
      text << (m.first == measures[0].first ? " " : "; ") << m.first << " " << v.front() << " / " << median << " / " << v.back();
    }
    json_.end();
    return text.str();
  }

  /// r.augmented: the input with the nodes of the lines; returns the number of nodes inserted
  std::size_t augment(Results& r) const
  {
    r.augmented = r.input;
    return RV::augment_point_set(r.augmented, r.lines);
  }

  void segment(Results& r)
  {
    Progress_bar bar("segmentation", o_.quiet);
    r.patch.assign(r.input.size(), 0);
    const auto np = RV::parameters::point_map(r.input.point_map())
                      .average_spacing(r.rho)
                      .barrier_width(o_.barrier_width.resolve(r.rho))
                      .gap_closing_length(o_.gap_closing.resolve(r.rho))
                      .minimum_patch_size(o_.min_patch_size);
    auto run = [&](const auto& parameters) {
      return CGAL::segment_by_feature_lines<Concurrency_tag>(r.input, r.lines, Patch_map{&r.patch}, parameters);
    };
    // the crease angle is passed only when given: its default is the package's
    r.patches = o_.min_crease_angle < 0. ? run(np) : run(np.minimum_crease_angle(o_.min_crease_angle));
    timing("segmentation", bar.finish());
    json_.begin("segmentation");
    json_.value("patches", r.patches);
    json_.end();
    say() << r.patches << " patches bounded by the feature lines\n";
  }

  void enhance(Results& r)
  {
    const RV::Enhancement_mode mode = o_.mode == "sharp" ? RV::Enhancement_mode::SHARPEN
                                      : o_.mode == "cad" ? RV::Enhancement_mode::CAD
                                                         : RV::Enhancement_mode::CONFORMAL;
    // conformal needs an amplitude: 3 rho by default (a visible but moderate change)
    double amplitude = o_.amplitude.resolve(r.rho);
    if (mode == RV::Enhancement_mode::CONFORMAL && !o_.amplitude.set && !o_.adaptive) amplitude = 3. * r.rho;
    // only the before/after picture reads the augmented cloud again
    if (o_.render) r.enhanced = r.augmented;
    r.enhanced_in_place = !o_.render;
    Point_set& cloud = r.enhanced_in_place ? r.augmented : r.enhanced;
    Progress_bar bar("enhancement", o_.quiet);
    const RV::Enhancement_result<Kernel> result = CGAL::enhance_features<Concurrency_tag>(
      cloud, r.lines,
      RV::parameters::combine(
        cloud.parameters(),
        RV::parameters::enhancement_mode(mode)
          .enhancement_amplitude(amplitude)
          .position_weight(o_.position_weight)
          .enhance_radius(o_.enhance_radius.resolve(r.rho))
          .maintain_radius(o_.maintain_radius.resolve(r.rho))
          .adaptive_regions(o_.adaptive)
          .enhancement_parameterization(o_.free_3d ? RV::Enhancement_parameterization::FREE_3D
                                                   : RV::Enhancement_parameterization::Z_ONLY)
          .rotation_optimization(o_.rotation)
          .average_spacing(r.rho)
          .callback(bar.callback())));
    timing("enhancement", bar.finish());
    json_.begin("enhancement");
    json_.value("mode", o_.mode);
    if (amplitude == 0.) json_.value("amplitude", "auto");
    else json_.value("amplitude", amplitude);
    json_.value("mean_amplitude", CGAL::to_double(result.mean_amplitude));
    json_.value("position_weight", o_.position_weight);
    json_.value("adaptive_regions", o_.adaptive);
    json_.value("parameterization", o_.free_3d ? "free_3d" : "z_only");
    json_.value("rotation_optimization", o_.rotation);
    json_.value("status", result.message);
    json_.value("enhanced_points", result.enhanced_points);
    json_.value("maintained_points", result.maintained_points);
    json_.value("unknowns", result.unknowns);
    json_.end();
    say() << "enhancement (" << o_.mode << ", amplitude "
          << (amplitude == 0. ? std::string("auto") : std::to_string(amplitude)) << ", mean "
          << CGAL::to_double(result.mean_amplitude) << ", lambda " << o_.position_weight << "): " << result.message
          << "\n";
    if (result.status == RV::Enhancement_status::NOTHING_TO_ENHANCE) {
      // not an error, but said: the enhanced cloud is written unchanged, so that a script that asked
      // for it finds it, and stderr and the summary's "status" tell why
      std::cerr << "ridge_valley_3: warning: " << result.message << ": the enhanced cloud is the input, unchanged\n";
      r.has_enhanced = true;
      return;
    }
    if (!result.success()) throw Processing_error("enhancement failed: " + result.message);
    r.has_enhanced = true;
  }

  void record_timings()
  {
    json_.begin("seconds");
    for (const auto& t : timings_) json_.value(t.first, t.second);
    json_.end();
  }

private:
  /// the per-point records, sized for the package to write into (point_records.h); `normals` receives
  /// the MLS normals of a cloud without normals
  static Curvature_write_map<Point_set, Kernel> curvature_records(Results& r, std::vector<Vector>& normals)
  {
    r.curvature.assign(r.input.size(), Point_curvature_values());
    r.status.assign(r.input.size(), RV::Fit_status::SUCCESS);
    Curvature_write_map<Point_set, Kernel> map;
    map.values = &r.curvature;
    if (!r.input.has_normal_map()) {
      normals.assign(r.input.size(), CGAL::NULL_VECTOR);
      map.normals = &normals;
    }
    return map;
  }

  /// counts the stray points of the fit outcomes; a cloud without normals gets the MLS `normals`,
  /// oriented as the normals the package estimated (jet fits within the normal radius, spanning-tree
  /// orientation)
  void collect(Results& r, std::vector<Vector>& normals)
  {
    r.stray_points = std::size_t(std::count(r.status.begin(), r.status.end(), RV::Fit_status::STRAY_POINT));
    json_.value("stray_points", r.stray_points);
    if (r.stray_points > 0)
      say() << r.stray_points << " stray points left out (far from the surface; outlier = 1 in _points.ply)\n";
    if (r.input.has_normal_map()) return;
    r.input.add_normal_map();
    std::size_t missing = 0;
    for (Point_set::Index i : r.input) {
      const Vector& n = normals[std::size_t(i)];
      r.input.normal(i) = n;
      missing += !(n.squared_length() > 0.);
    }
    std::vector<Vector>().swap(normals);
    if (missing > 0) copy_nearest_normals(r.input);
    r.normals_estimated = true;
    say() << "normals estimated (jet fits within the normal radius " << (o_.normal_radius.set ? o_.normal_radius.resolve(r.rho) : radius_)
          << ", spanning-tree orientation; the points keep the MLS normals)\n";
  }

  /// the package's rho, through its own search structure: points at one position count once there,
  /// where CGAL::compute_average_spacing()'s kd-tree overflows the stack on 10^4 copies of a point
  static double package_spacing(const Point_set& s)
  {
    namespace RVI = CGAL::Ridge_valley_3::internal;
    RVI::Point_cloud cloud;
    RVI::copy_points(s, s.point_map(), cloud, "ridge_valley_3");
    RVI::build_search_structure<Concurrency_tag>(cloud, 0.);
    return cloud.spacing;
  }

  /// points whose MLS fit was degenerate (no normal) take the normal of the nearest point that has one
  /// (the package's kd-tree, safe on coincident points)
  static void copy_nearest_normals(Point_set& s)
  {
    namespace RVI = CGAL::Ridge_valley_3::internal;
    std::vector<Point_set::Index> with;
    std::vector<RVI::Dpoint> at;
    for (Point_set::Index i : s)
      if (s.normal(i).squared_length() > 0.) {
        with.push_back(i);
        at.push_back(RVI::to_double_point(s.point(i)));
      }
    if (with.empty()) throw Input_error("the points span no surface: no normal could be estimated (give normals or more points)");
    const RVI::Neighbor_query query(at);
    std::vector<std::size_t> nn;
    for (Point_set::Index i : s) {
      if (s.normal(i).squared_length() > 0.) continue;
      query.k_nearest(RVI::to_double_point(s.point(i)), 1, nn);
      s.normal(i) = s.normal(with[nn.front()]);
    }
  }

  void timing(const std::string& step, double seconds) { timings_.emplace_back(step, seconds); }

  struct Null_buffer : std::streambuf { int overflow(int c) override { return c; } };
  Null_buffer null_buffer_;
  std::ostream null_{&null_buffer_};

  const Options& o_;
  Json_writer& json_;
  double radius_ = 0.;
  std::vector<std::pair<std::string, double> > timings_;
};

} // namespace rv3_tool

#endif // RV3_TOOL_PIPELINE_H
