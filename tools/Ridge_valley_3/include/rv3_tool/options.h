// Command-line options of ridge_valley_3: one flag per parameter of the package's functions.
// Lengths are given in the unit of the coordinates or, with the suffix "rho", in multiples of the
// average spacing (for example `--radius 3rho`); the values used are printed and saved in the summary.
// CLI11 parses and checks them; the errors are worded by the program and name the flag or value.

#ifndef RV3_TOOL_OPTIONS_H
#define RV3_TOOL_OPTIONS_H

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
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
  std::vector<std::string> outputs;  // --outputs: the files to write (empty: every one of the step)

  // curvature and detection
  Length spacing, radius, gaussian_width, normal_radius, epd_threshold;
  unsigned int scales = 0;
  bool screening = true;
  bool paper_criterion = false;  // --criterion paper
  std::string curvature_estimator;  // --curvature-estimator slope|mls (empty: the package's default)
  // lines
  Length max_link, min_spur, min_line, merge_distance;
  bool twofold_normals = false;  // the augmented cloud: each node twice, with its two side normals
  // the significance rule: thresholds, or RV::automatic_threshold (--min-line-angle/--min-line-contrast auto)
  double min_line_angle = -1., min_line_contrast = -1.;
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
    "              (absent normals are estimated by jet fitting and oriented region by region)\n"
    "\n"
    "Output\n"
    "  -o, --output-dir DIR     directory of the outputs (default out; created)\n"
    "  --name NAME              prefix of the output files (default: the input's file stem)\n"
    "  --outputs LIST           write only these files, comma-separated among points, features, lines,\n"
    "                           augmented, segments, enhanced (default: all of the step; the summary always)\n"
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
    "  --min-line-angle A|auto  lines of a smaller crease angle (degrees, the median angle between\n"
    "                           their side normals) are dropped; auto (default): half that of the\n"
    "                           most pronounced lines (length-weighted 90th percentile); 0 keeps all\n"
    "  --min-line-contrast C|auto  lines of a smaller contrast (in [0, 1], how much their curvature\n"
    "                           falls across the neighbourhood) are dropped; auto (default) as above\n"
    "                           The later steps (segment, enhance) use the lines kept.\n"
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

// ---- values: the checks return the error message, empty when the text is good

inline std::string not_a_number(const std::string& text) { return "'" + text + "' is not a finite number"; }

/// strtod's value of the whole `text`, if it is a finite number
inline bool finite_number(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(value);
}

/// a finite number, its text rewritten with 17 significant digits: CLI11 converts with strtold, and rounding
/// that to a double differs from strtod in the last bit for some decimals (0.002877, for one); 17 digits of
/// strtod's value convert back to exactly that double
inline CLI::Validator finite_number_text()
{
  return CLI::Validator([](std::string& text) {
    double value;
    if (!finite_number(text, value)) return not_a_number(text);
    char digits[32];
    std::snprintf(digits, sizeof digits, "%.17g", value);
    text = digits;
    return std::string();
  }, "NUMBER");
}

/// counts may be written as any number ("1e5"), as in the usage text
inline std::string count_error(const std::string& text)
{
  double value;
  if (!finite_number(text, value)) return not_a_number(text);
  if (value < 0. || value != std::floor(value) || value > 1e12) return "'" + text + "' is not a non-negative integer";
  return std::string();
}

inline unsigned long long count_value(const std::string& text)  // text passed count_error
{
  return static_cast<unsigned long long>(std::strtod(text.c_str(), nullptr));
}

/// a count, its text rewritten as the digits that CLI11's integer conversion reads
inline CLI::Validator count_text()
{
  return CLI::Validator([](std::string& text) {
    const std::string error = count_error(text);
    if (error.empty()) text = std::to_string(count_value(text));
    return error;
  }, "N");
}

/// a CLI11 check that reports its failure in the program's words
inline CLI::Validator worded(const CLI::Validator& check, std::function<std::string(const std::string&)> message)
{
  return CLI::Validator([check, message](std::string& text) {
    const std::string& unchanged = text;  // CLI11's checks read a copy of it
    return check(unchanged).empty() ? std::string() : message(text);
  }, "");
}

inline CLI::Validator worded(const CLI::Validator& check, const std::string& message)
{
  return worded(check, [message](const std::string&) { return message; });
}

/// "3rho": the number before the suffix, and whether there is one
inline bool strip_rho(const std::string& text, std::string& number)
{
  const bool in_rho = text.size() > 3 && text.compare(text.size() - 3, 3, "rho") == 0;
  number = in_rho ? text.substr(0, text.size() - 3) : text;
  return in_rho;
}

/// "0.02" or "3rho"; `allow_negative` only for the conformal amplitude
inline std::string length_error(const std::string& text, bool allow_negative)
{
  std::string number;
  strip_rho(text, number);
  double value;
  if (!finite_number(number, value)) return not_a_number(number);
  if (value < 0. && !allow_negative) return "a length must not be negative (got " + text + ")";
  if (value == 0. && !allow_negative) return "a length must be positive (omit the flag for the default)";
  return std::string();
}

inline Length length_value(const std::string& text)  // text passed length_error
{
  Length l;
  l.set = true;
  std::string number;
  l.in_rho = strip_rho(text, number);
  l.value = std::strtod(number.c_str(), nullptr);
  return l;
}

inline std::string amplitude_error(const std::string& text)
{
  if (text == "auto") return std::string();
  const std::string error = length_error(text, true);
  if (!error.empty()) return error;
  return length_value(text).value == 0. ? "must not be 0 (use auto or omit it)" : std::string();
}

/// "30,35": the texts either side of the first `separator`
inline bool split_at(const std::string& text, char separator, std::string& first, std::string& second)
{
  const std::size_t at = text.find(separator);
  if (at == std::string::npos) return false;
  first = text.substr(0, at);
  second = text.substr(at + 1);
  return true;
}

inline std::string view_error(const std::string& text)
{
  std::string azimuth, elevation;
  if (!split_at(text, ',', azimuth, elevation)) return "expected AZ,EL in degrees, got '" + text + "'";
  double az, el;
  if (!finite_number(azimuth, az)) return not_a_number(azimuth);
  if (!finite_number(elevation, el)) return not_a_number(elevation);
  return std::abs(el) > 90. ? "the elevation must lie in [-90, 90]" : std::string();
}

inline std::string image_size_error(const std::string& text)
{
  std::string width, height;
  if (!split_at(text, 'x', width, height)) return "expected WxH, got '" + text + "'";
  for (const std::string& side : {width, height}) {
    const std::string error = count_error(side);
    if (!error.empty()) return error;
  }
  for (const std::string& side : {width, height})
    if (count_value(side) < 16 || count_value(side) > 8192) return "16 to 8192 pixels per side";
  return std::string();
}

// ---- kinds of option: CLI11 checks the text, then converts it into the option's field

/// a flag that sets `target` to `value`; a value given to it (--quiet=yes) is refused
inline void add_switch(CLI::App& app, const std::string& flag, bool& target, bool value)
{
  app.add_flag_callback(flag, [&target, value] { target = value; })->disable_flag_override();
}

template <typename Number>
CLI::Option* add_number(CLI::App& app, const std::string& flag, Number& target)
{
  return app.add_option(flag, target)->transform(finite_number_text());
}

template <typename Count>
CLI::Option* add_count(CLI::App& app, const std::string& flag, Count& target)
{
  return app.add_option(flag, target)->transform(count_text());
}

inline void add_length(CLI::App& app, const std::string& flag, Length& target)
{
  app.add_option_function<std::string>(flag, [&target](const std::string& text) { target = length_value(text); })
    ->check([](const std::string& text) { return length_error(text, false); });
}

inline void add_choice(CLI::App& app, const std::string& flag, std::string& target,
                       const std::vector<std::string>& choices, const std::string& expected)
{
  app.add_option(flag, target)->check(worded(CLI::IsMember(choices), expected));
}

// ---- the options, grouped as in the usage text

/// the names of --outputs: the files of the steps, by their suffix (_points.ply, _features.ply, ...)
inline const std::vector<std::string>& output_names()
{
  static const std::vector<std::string> names = {"points", "features", "lines", "augmented", "segments", "enhanced"};
  return names;
}

inline void add_output_options(CLI::App& app, Options& o)
{
  app.add_option("-o,--output-dir", o.output_dir);
  app.add_option("--name", o.name);
  app.add_option("--outputs", o.outputs)
    ->delimiter(',')
    ->check(worded(CLI::IsMember(output_names()), [](const std::string& text) {
      return "unknown output '" + text + "' (expected points, features, lines, augmented, segments or enhanced)";
    }));
  add_switch(app, "--ascii", o.ascii, true);
  add_switch(app, "--render", o.render, true);
  app.add_option_function<std::string>("--view", [&o](const std::string& text) {
       std::string azimuth, elevation;
       split_at(text, ',', azimuth, elevation);
       o.azimuth = std::strtod(azimuth.c_str(), nullptr);
       o.elevation = std::strtod(elevation.c_str(), nullptr);
     })->check(view_error);
  app.add_option_function<std::string>("--image-size", [&o](const std::string& text) {
       std::string width, height;
       split_at(text, 'x', width, height);
       o.image_width = static_cast<int>(count_value(width));
       o.image_height = static_cast<int>(count_value(height));
     })->check(image_size_error);
  add_switch(app, "--quiet", o.quiet, true);
  add_count(app, "--threads", o.threads)->check(worded(CLI::Range(1ull, 4096ull), "expected 1 to 4096"));
}

inline void add_detection_options(CLI::App& app, Options& o)
{
  add_length(app, "--spacing", o.spacing);
  add_length(app, "--radius", o.radius);
  add_length(app, "--gaussian-width", o.gaussian_width);
  add_length(app, "--normal-radius", o.normal_radius);
  add_length(app, "--epd-threshold", o.epd_threshold);
  add_count(app, "--scales", o.scales)->check(worded(CLI::Range(0ull, 16ull), "expected 0 (automatic) to 16"));
  add_switch(app, "--no-screening", o.screening, false);
  app.add_option_function<std::string>("--criterion", [&o](const std::string& c) { o.paper_criterion = c == "paper"; })
    ->check(worded(CLI::IsMember({"default", "paper"}), "expected default or paper"));
  add_choice(app, "--curvature-estimator", o.curvature_estimator, {"slope", "mls"}, "expected slope or mls");
}

/// "auto" (the automatic threshold, -1) or a number in [0, `high`]
inline CLI::Option* add_threshold(CLI::App& app, const std::string& flag, double& target, double high, const std::string& what)
{
  return app.add_option_function<std::string>(flag, [&target](const std::string& text) {
       target = text == "auto" ? -1. : std::strtod(text.c_str(), nullptr);
     })->check([high, what](const std::string& text) {
       double value;
       if (text == "auto") return std::string();
       if (!finite_number(text, value)) return not_a_number(text);
       return value >= 0. && value <= high ? std::string() : what + " or auto, got '" + text + "'";
     });
}

inline void add_line_options(CLI::App& app, Options& o)
{
  add_length(app, "--max-link", o.max_link);
  add_length(app, "--min-spur", o.min_spur);
  add_length(app, "--min-line", o.min_line);
  add_length(app, "--merge-distance", o.merge_distance);
  add_switch(app, "--twofold-normals", o.twofold_normals, true);
  add_threshold(app, "--min-line-angle", o.min_line_angle, 180., "an angle in [0, 180] degrees");
  add_threshold(app, "--min-line-contrast", o.min_line_contrast, 1., "a contrast in [0, 1]");
}

inline void add_segmentation_options(CLI::App& app, Options& o)
{
  add_length(app, "--barrier-width", o.barrier_width);
  add_length(app, "--gap-closing", o.gap_closing);
  add_number(app, "--min-crease-angle", o.min_crease_angle)
    ->check(worded(CLI::Range(0., 180.), "an angle in [0, 180] degrees"));
  add_count(app, "--min-patch-size", o.min_patch_size);
}

inline void add_enhancement_options(CLI::App& app, Options& o)
{
  app.add_option("--mode", o.mode)->check(worded(CLI::IsMember({"conformal", "sharp", "cad"}), [](const std::string& m) {
    return "expected conformal, sharp or cad, got '" + m + "'";
  }));
  app.add_option_function<std::string>("--amplitude", [&o](const std::string& text) {
       if (text == "auto") o.amplitude_auto = true;
       else o.amplitude = length_value(text);
     })->check(amplitude_error);
  // lambda lies in (0, 1]: the smallest positive double bounds it below
  add_number(app, "--position-weight", o.position_weight)
    ->check(worded(CLI::Range(std::numeric_limits<double>::denorm_min(), 1.), "lambda must lie in (0, 1]"));
  add_length(app, "--enhance-radius", o.enhance_radius);
  add_length(app, "--maintain-radius", o.maintain_radius);
  add_switch(app, "--adaptive", o.adaptive, true);
  add_switch(app, "--free-3d", o.free_3d, true);
  add_switch(app, "--no-rotation", o.rotation, false);
}

inline void add_sample_options(CLI::App& app, Options& o)
{
  add_count(app, "--points", o.sample_points)
    ->check(worded(CLI::Range(100ull, 100000000ull), "expected 100 to 1e8"));
  add_choice(app, "--sampling", o.sampling, {"even", "random", "scans"}, "expected even, random or scans");
  add_number(app, "--scan-gap", o.scan_gap)->check(worded(CLI::Range(1., 50.), "expected 1 to 50 spacings"));
  add_number(app, "--blur", o.blur)->check(worded(CLI::Range(0., 100.), "expected 0 to 100 spacings"));
  add_number(app, "--noise", o.noise)->check(worded(CLI::Range(0., 10.), "expected 0 to 10 spacings"));
  // any count up to 1e12 is a seed, taken modulo 2^32
  app.add_option_function<unsigned long long>("--seed", [&o](unsigned long long s) {
       o.seed = static_cast<unsigned int>(s);
     })->transform(count_text());
}

// ---- errors

/// CLI11's error in the program's words, which name the flag: "option --radius needs a value"
inline Usage_error in_program_words(const CLI::ParseError& e)
{
  const std::string message = e.what();
  if (dynamic_cast<const CLI::ValidationError*>(&e)) return Usage_error("option " + message);  // "--radius: ..."
  if (!dynamic_cast<const CLI::ArgumentMismatch*>(&e)) return Usage_error(message);
  // "--radius: 1 required TEXT missing", or "quiet was given a disallowed flag override" (no dashes)
  std::string flag = message.substr(0, message.find_first_of(": "));
  if (!flag.empty() && flag[0] != '-') flag = (flag.size() == 1 ? "-" : "--") + flag;
  const bool value_given_to_flag = message.find("flag override") != std::string::npos;
  return Usage_error("option " + flag + (value_given_to_flag ? " takes no value" : " needs a value"));
}

/// CLI11 keeps the arguments that match no option nor free positional; a misspelt option is the likelier
/// mistake, so it is reported first
inline void reject_extras(const std::vector<std::string>& extras)
{
  for (const std::string& a : extras)
    if (a.size() > 1 && a[0] == '-')
      throw Usage_error("unknown option '" + (a.compare(0, 2, "--") == 0 ? a.substr(0, a.find('=')) : a) + "'");
  if (!extras.empty()) throw Usage_error("unexpected argument '" + extras.front() + "'");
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

/// the checks that involve several options
inline void check_combinations(const Options& o)
{
  if (o.amplitude_auto && o.mode == "conformal")
    throw Usage_error("option --amplitude auto: only for --mode sharp or cad (conformal needs a value)");
  if (o.enhance_radius.set && o.maintain_radius.set && o.maintain_radius.in_rho == o.enhance_radius.in_rho &&
      o.maintain_radius.value < o.enhance_radius.value)
    throw Usage_error("option --maintain-radius must not be smaller than --enhance-radius");
}

} // namespace detail

/// Parses argv; throws Usage_error. Sets `help` / `version` instead of failing for those flags.
inline Options parse_options(int argc, char** argv, bool& help, bool& version)
{
  using namespace detail;
  Options o;
  help = version = false;
  CLI::App app("", "ridge_valley_3");
  // --help and --version answer where they stand (before any later bad option); the help is usage_text()
  app.set_help_flag();
  app.add_flag_callback("-h,--help", [] { throw CLI::CallForHelp(); })->disable_flag_override();
  app.set_version_flag("--version", "");
  app.allow_extras();  // reported in the program's words by reject_extras
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
  std::string step;
  app.add_option("STEP", step);
  app.add_option("INPUT", o.input);
  add_output_options(app, o);
  add_detection_options(app, o);
  add_line_options(app, o);
  add_segmentation_options(app, o);
  add_enhancement_options(app, o);
  add_sample_options(app, o);
  // each option checked where it stands: the first bad value on the command line is the one reported
  for (CLI::Option* option : app.get_options()) option->trigger_on_parse();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    help = true;
    return o;
  } catch (const CLI::CallForVersion&) {
    version = true;
    return o;
  } catch (const CLI::ParseError& e) {
    throw in_program_words(e);
  }
  reject_extras(app.remaining());
  if (app.count("STEP") == 0) throw Usage_error("missing STEP and INPUT");
  if (app.count("INPUT") == 0) throw Usage_error("missing INPUT");
  o.step = parse_step(step);  // after the options: a bad option is reported before a bad step
  check_combinations(o);
  return o;
}

} // namespace rv3_tool

#endif // RV3_TOOL_OPTIONS_H
