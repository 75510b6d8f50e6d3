// Command-line options of ridge_valley_3: one flag per parameter of the package's functions.
// Lengths are given in the unit of the coordinates or, with the suffix "rho", in multiples of the
// average spacing (for example `--radius 3rho`); the values used are printed and saved in the summary.

#ifndef RV3_TOOL_OPTIONS_H
#define RV3_TOOL_OPTIONS_H

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace rv3_tool {

/// a bad command line: reported with the usage hint and exit code 2
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// A length option: unset (the package's default), absolute, or a multiple of the spacing rho.
struct Length
{
  bool set = false;
  bool in_rho = false;
  double value = 0.;
  double resolve(double rho) const { return !set ? 0. : (in_rho ? value * rho : value); }
};

enum class Step { CURVATURE, DETECT, LINES, ENHANCE, ALL, SAMPLE, SEGMENT };

struct Options
{
  Step step = Step::ALL;
  std::string input;
  std::string output_dir = "out";
  std::string name;  // prefix of the output files (default: the input's file stem)
  bool ascii = false;
  bool render = false;
  double azimuth = 30., elevation = 35.;
  int image_width = 1200, image_height = 900;
  bool quiet = false;
  unsigned int threads = 0;  // 0: all cores

  // curvature and detection
  Length spacing, radius, gaussian_width, normal_radius, epd_threshold;
  unsigned int scales = 0;
  bool screening = true;
  bool paper_criterion = false;  // --criterion paper
  std::string curvature_estimator;  // --curvature-estimator slope|mls (empty: the package's default)
  // lines
  Length max_link, min_spur, min_line, merge_distance;
  bool twofold_normals = false;  // the augmented cloud: each node twice, with its two side normals
  // segmentation
  Length barrier_width, gap_closing;
  std::size_t min_patch_size = 0;  // 0: the package's default
  double min_crease_angle = -1.;    // degrees; negative: the package's default
  // enhancement
  std::string mode = "conformal";  // conformal | sharp | cad
  bool amplitude_auto = false;
  Length amplitude;
  double position_weight = 0.5;
  Length enhance_radius, maintain_radius;
  bool adaptive = false;
  bool free_3d = false;
  bool rotation = true;
  // sample (mesh to point cloud)
  std::size_t sample_points = 30000;
  std::string sampling = "even";  // even (blue noise) | random (area-uniform) | scans (scan lines)
  double scan_gap = 3.;  // distance between scan planes, in spacings of an even sample of as many points
  double blur = 0.;  // blur radius in multiples of the sample spacing (0: sharp)
  double noise = 0.; // standard deviation of Gaussian noise added to the positions, in sample spacings
  unsigned int seed = 1;
};

inline const char* usage_text()
{
  return
    "Usage: ridge_valley_3 STEP INPUT [options]\n"
    "Ridge/valley feature lines of a point cloud and their enhancement (Nie et al., position and normal guidance).\n"
    "\n"
    "STEP\n"
    "  curvature   MLS mean, Gaussian and principal curvatures of every point\n"
    "  detect      curvature, then ridge/valley points by the extreme-point-distance criterion\n"
    "  lines       detect, then feature polylines and the augmented cloud P' = P u Pf\n"
    "  enhance     lines, then feature enhancement (--mode)\n"
    "  segment     lines, then the patches that the lines bound (_segments.ply, property patch)\n"
    "  all         every step and every output (enhance and segment)\n"
    "  sample      sample the surface of an OFF triangle mesh into a point cloud with normals\n"
    "INPUT         PLY, XYZ, OFF (vertices) or PWN point file, with or without normals\n"
    "              (absent normals are estimated by jet fitting and oriented by a spanning tree)\n"
    "\n"
    "Output\n"
    "  -o, --output-dir DIR     directory of the outputs (default out; created)\n"
    "  --name NAME              prefix of the output files (default: the input's file stem)\n"
    "  --ascii                  ASCII PLY instead of binary\n"
    "  --render                 also write PNG pictures (curvature, EPD heat map, lines, before/after)\n"
    "  --view AZ,EL             camera azimuth and elevation in degrees (default 30,35)\n"
    "  --image-size WxH         size of each picture in pixels (default 1200x900)\n"
    "  --quiet                  no progress bars nor report\n"
    "  --threads N              worker threads (default: all cores; 1 = sequential)\n"
    "Lengths L are in the unit of the coordinates, or multiples of the average spacing with the suffix rho (3rho).\n"
    "Curvature and detection\n"
    "  --spacing L              average spacing rho (default: mean distance to the 6 nearest points)\n"
    "  --radius L               neighbourhood radius r of the MLS surface and the EPD fits (default 3rho)\n"
    "  --gaussian-width L       MLS Gaussian width h (default r/3)\n"
    "  --normal-radius L        radius of normal estimation when the input has none (default r)\n"
    "  --epd-threshold L        EPD threshold tau (default rho)\n"
    "  --scales N               number of scales (default 0: automatic; 1: the paper's single scale)\n"
    "  --no-screening           no convexity/connectivity screening of the EPD neighbours\n"
    "  --criterion C            default, or paper: the paper's test alone (one scale, no acceptance rule,\n"
    "                           implicit MLS curvature, no noise handling)\n"
    "  --curvature-estimator E  slope (the slope-fitted cubic, default) or mls (the implicit MLS of\n"
    "                           equations (1)-(2), the default with --criterion paper)\n"
    "Lines\n"
    "  (defaults in multiples of s, the spacing of the scales that found the points, often rho)\n"
    "  --max-link L             longest spanning-tree edge (default 4s)\n"
    "  --min-spur L             spurs shorter than this are pruned (default 4s)\n"
    "  --min-line L             lines shorter than this are dropped (default 5s)\n"
    "  --merge-distance L       feature points closer than this are merged (default 0.5s)\n"
    "  --twofold-normals        _augmented.ply holds each line node twice, with the normals of its\n"
    "                           two sides (the paper's twofold normal at sharp edges); by default once,\n"
    "                           with the node's normal; the enhancement starts from the latter\n"
    "Segmentation\n"
    "  --barrier-width L        points closer than this to a line are barrier points (default 1.5rho)\n"
    "  --gap-closing L          longest extension of a free line end (default 8rho)\n"
    "  --min-crease-angle A     lines of a smaller crease angle (degrees, between their side normals)\n"
    "                           bound no patch (default 20)\n"
    "  --min-patch-size N       patches of fewer points are merged into a neighbour (default: the\n"
    "                           points of a disc of radius 5rho)\n"
    "Enhancement\n"
    "  --mode conformal|sharp|cad   conformal amplitude, sharp feature recovery, or CAD restoration\n"
    "  --amplitude L|auto       amplitude delta (conformal default 3rho; sharp/cad default auto);\n"
    "                           a negative conformal amplitude attenuates the features\n"
    "  --position-weight W      lambda of objective (7), in (0, 1] (default 0.5)\n"
    "  --enhance-radius L       enhance region (default 3|delta|, or 5rho when automatic)\n"
    "  --maintain-radius L      outer radius of the maintain region (default 5|delta|)\n"
    "  --adaptive               amplitude and regions per node from its affiliated points (dense lines)\n"
    "  --free-3d                three unknowns per point instead of the height-field parameterization\n"
    "  --no-rotation            no rotation optimization of the node frames (equations (8)-(9))\n"
    "Sample (INPUT is an OFF triangle mesh)\n"
    "  --points N               number of samples (default 30000)\n"
    "  --sampling even|random|scans  blue noise (default); area-uniform random; or parallel scan\n"
    "                           lines, dense along each line (as a line scanner)\n"
    "  --scan-gap G             scan lines G spacings apart (default 3; spacing of an even sample)\n"
    "  --blur B                 rounds the sharp edges over B sample spacings: a Gaussian of standard\n"
    "                           deviation B/2 spacings (default 0)\n"
    "  --noise S                adds Gaussian noise of standard deviation S spacings and drops the\n"
    "                           normals, as a scan (default 0)\n"
    "  --seed S                 random seed (default 1)\n"
    "  -h, --help               this text;  --version   the version\n";
}

namespace detail {

inline double parse_number(const std::string& flag, const std::string& text)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw Usage_error("option " + flag + ": '" + text + "' is not a finite number");
  return v;
}

inline unsigned long parse_count(const std::string& flag, const std::string& text)
{
  const double v = parse_number(flag, text);
  if (v < 0. || v != std::floor(v) || v > 1e12)
    throw Usage_error("option " + flag + ": '" + text + "' is not a non-negative integer");
  return static_cast<unsigned long>(v);
}

/// "0.02" or "3rho"; `allow_negative` only for the conformal amplitude
inline Length parse_length(const std::string& flag, const std::string& text, bool allow_negative = false)
{
  Length l;
  l.set = true;
  std::string number = text;
  if (number.size() > 3 && number.compare(number.size() - 3, 3, "rho") == 0) {
    l.in_rho = true;
    number.resize(number.size() - 3);
  }
  l.value = parse_number(flag, number);
  if (l.value < 0. && !allow_negative)
    throw Usage_error("option " + flag + ": a length must not be negative (got " + text + ")");
  if (l.value == 0. && !allow_negative)
    throw Usage_error("option " + flag + ": a length must be positive (omit the flag for the default)");
  return l;
}

inline Step parse_step(const std::string& s)
{
  if (s == "curvature") return Step::CURVATURE;
  if (s == "detect") return Step::DETECT;
  if (s == "lines") return Step::LINES;
  if (s == "enhance") return Step::ENHANCE;
  if (s == "all") return Step::ALL;
  if (s == "sample") return Step::SAMPLE;
  if (s == "segment") return Step::SEGMENT;
  throw Usage_error("unknown step '" + s + "' (curvature, detect, lines, enhance, segment, all or sample)");
}

} // namespace detail

/// Parses argv; throws Usage_error. Sets `help` / `version` instead of failing for those flags.
inline Options parse_options(int argc, char** argv, bool& help, bool& version)
{
  using namespace detail;
  Options o;
  help = version = false;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    // --flag=value as well as --flag value (a negative number after a flag is a value)
    std::string inline_value;
    bool has_inline = false;
    const std::size_t eq = a.find('=');
    if (a.compare(0, 2, "--") == 0 && eq != std::string::npos) {
      inline_value = a.substr(eq + 1);
      a.resize(eq);
      has_inline = true;
    }
    auto value = [&]() -> std::string {
      if (has_inline) { has_inline = false; return inline_value; }
      if (i + 1 >= argc) throw Usage_error("option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "-h" || a == "--help") { help = true; return o; }
    else if (a == "--version") { version = true; return o; }
    else if (a == "-o" || a == "--output-dir") o.output_dir = value();
    else if (a == "--name") o.name = value();
    else if (a == "--ascii") o.ascii = true;
    else if (a == "--render") o.render = true;
    else if (a == "--view") {
      const std::string v = value();
      const std::size_t comma = v.find(',');
      if (comma == std::string::npos) throw Usage_error("option --view: expected AZ,EL in degrees, got '" + v + "'");
      o.azimuth = parse_number(a, v.substr(0, comma));
      o.elevation = parse_number(a, v.substr(comma + 1));
      if (std::abs(o.elevation) > 90.) throw Usage_error("option --view: the elevation must lie in [-90, 90]");
    }
    else if (a == "--image-size") {
      const std::string v = value();
      const std::size_t x = v.find('x');
      if (x == std::string::npos) throw Usage_error("option --image-size: expected WxH, got '" + v + "'");
      const unsigned long w = parse_count(a, v.substr(0, x)), h = parse_count(a, v.substr(x + 1));
      if (w < 16 || h < 16 || w > 8192 || h > 8192) throw Usage_error("option --image-size: 16 to 8192 pixels per side");
      o.image_width = static_cast<int>(w);
      o.image_height = static_cast<int>(h);
    }
    else if (a == "--quiet") o.quiet = true;
    else if (a == "--threads") {
      const unsigned long t = parse_count(a, value());
      if (t == 0 || t > 4096) throw Usage_error("option --threads: expected 1 to 4096");
      o.threads = static_cast<unsigned int>(t);
    }
    else if (a == "--spacing") o.spacing = parse_length(a, value());
    else if (a == "--radius") o.radius = parse_length(a, value());
    else if (a == "--gaussian-width") o.gaussian_width = parse_length(a, value());
    else if (a == "--normal-radius") o.normal_radius = parse_length(a, value());
    else if (a == "--epd-threshold") o.epd_threshold = parse_length(a, value());
    else if (a == "--scales") {
      const unsigned long s = parse_count(a, value());
      if (s > 16) throw Usage_error("option --scales: expected 0 (automatic) to 16");
      o.scales = static_cast<unsigned int>(s);
    }
    else if (a == "--no-screening") o.screening = false;
    else if (a == "--curvature-estimator") {
      o.curvature_estimator = value();
      if (o.curvature_estimator != "slope" && o.curvature_estimator != "mls")
        throw Usage_error("option --curvature-estimator: expected slope or mls");
    }
    else if (a == "--criterion") {
      const std::string c = value();
      if (c != "default" && c != "paper") throw Usage_error("option --criterion: expected default or paper");
      o.paper_criterion = c == "paper";
    }
    else if (a == "--max-link") o.max_link = parse_length(a, value());
    else if (a == "--barrier-width") o.barrier_width = parse_length(a, value());
    else if (a == "--gap-closing") o.gap_closing = parse_length(a, value());
    else if (a == "--min-crease-angle") {
      o.min_crease_angle = parse_number(a, value());
      if (o.min_crease_angle < 0. || o.min_crease_angle > 180.)
        throw Usage_error("option " + a + ": an angle in [0, 180] degrees");
    }
    else if (a == "--min-patch-size") o.min_patch_size = std::size_t(parse_count(a, value()));
    else if (a == "--min-spur") o.min_spur = parse_length(a, value());
    else if (a == "--min-line") o.min_line = parse_length(a, value());
    else if (a == "--merge-distance") o.merge_distance = parse_length(a, value());
    else if (a == "--twofold-normals") o.twofold_normals = true;
    else if (a == "--mode") {
      o.mode = value();
      if (o.mode != "conformal" && o.mode != "sharp" && o.mode != "cad")
        throw Usage_error("option --mode: expected conformal, sharp or cad, got '" + o.mode + "'");
    }
    else if (a == "--amplitude") {
      const std::string v = value();
      if (v == "auto") o.amplitude_auto = true;
      else {
        o.amplitude = parse_length(a, v, true);
        if (o.amplitude.value == 0.) throw Usage_error("option --amplitude: must not be 0 (use auto or omit it)");
      }
    }
    else if (a == "--position-weight") {
      o.position_weight = parse_number(a, value());
      if (!(o.position_weight > 0. && o.position_weight <= 1.))
        throw Usage_error("option --position-weight: lambda must lie in (0, 1]");
    }
    else if (a == "--enhance-radius") o.enhance_radius = parse_length(a, value());
    else if (a == "--maintain-radius") o.maintain_radius = parse_length(a, value());
    else if (a == "--adaptive") o.adaptive = true;
    else if (a == "--free-3d") o.free_3d = true;
    else if (a == "--no-rotation") o.rotation = false;
    else if (a == "--points") {
      const unsigned long n = parse_count(a, value());
      if (n < 100 || n > 100000000ul) throw Usage_error("option --points: expected 100 to 1e8");
      o.sample_points = n;
    }
    else if (a == "--sampling") {
      o.sampling = value();
      if (o.sampling != "even" && o.sampling != "random" && o.sampling != "scans")
        throw Usage_error("option --sampling: expected even, random or scans");
    }
    else if (a == "--scan-gap") {
      o.scan_gap = parse_number(a, value());
      if (!(o.scan_gap >= 1. && o.scan_gap <= 50.)) throw Usage_error("option --scan-gap: expected 1 to 50 spacings");
    }
    else if (a == "--blur") {
      o.blur = parse_number(a, value());
      if (o.blur < 0. || o.blur > 100.) throw Usage_error("option --blur: expected 0 to 100 spacings");
    }
    else if (a == "--noise") {
      o.noise = parse_number(a, value());
      if (o.noise < 0. || o.noise > 10.) throw Usage_error("option --noise: expected 0 to 10 spacings");
    }
    else if (a == "--seed") o.seed = static_cast<unsigned int>(parse_count(a, value()));
    else if (a.size() > 1 && a[0] == '-') throw Usage_error("unknown option '" + a + "'");
    else positional.push_back(a);
    if (has_inline) throw Usage_error("option " + a + " takes no value");
  }
  if (positional.size() != 2)
    throw Usage_error(positional.empty() ? "missing STEP and INPUT"
                      : positional.size() == 1 ? "missing INPUT" : "unexpected argument '" + positional[2] + "'");
  o.step = parse_step(positional[0]);
  o.input = positional[1];
  if (o.amplitude_auto && o.mode == "conformal")
    throw Usage_error("option --amplitude auto: only for --mode sharp or cad (conformal needs a value)");
  if (o.enhance_radius.set && o.maintain_radius.set && o.maintain_radius.in_rho == o.enhance_radius.in_rho &&
      o.maintain_radius.value < o.enhance_radius.value)
    throw Usage_error("option --maintain-radius must not be smaller than --enhance-radius");
  return o;
}

} // namespace rv3_tool

#endif // RV3_TOOL_OPTIONS_H
