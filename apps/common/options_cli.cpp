// SPDX-License-Identifier: GPL-3.0-or-later
#include "options_cli.h"

#include <cmath>
#include <exception>
#include <optional>
#include <string>

#include "powercrust/error.h"

namespace powercrust::app {
namespace {

// Defaults for the options whose value may be left out (--noise, --holes, --handles),
// chosen on the test shapes and the bunny scans.
constexpr const char* kDefaultLambda = "0.2";
// --sharp without --noise=L: clean samples have a small r'. Measured on 20k
// cubes and cylinders on cubes, three seeds each: mean edge distance
// 0.006-0.076 spacings at 0.05, 0.1 and 0.2 alike (the same-label pass does
// most of the work); at 0.1 the worst point is no farther than at the others.
constexpr double kSharpLambda = 0.1;
constexpr const char* kDefaultHoleFactor = "4";
constexpr const char* kDefaultHandleFactor = "2";

void add_basic_options(CLI::App& cli, Options& o) {
  cli.add_option("--deep-angle-cos", o.deep_intersection_cos,
                 "Polar balls intersect deeply when -cos(alpha) exceeds this (paper: 0.4)")
      ->check(CLI::Range(0.0, 0.999999))
      ->capture_default_str();
  cli.add_option("--box-scale", o.box_scale, "Size of the bounding box corners added (paper: 5)")
      ->check(CLI::Range(1.000001, 1e6))
      ->capture_default_str();
  cli.add_option("--weld-tolerance", o.weld_tolerance,
                 "Merge crust vertices closer than this fraction of the bounding-box diagonal")
      ->check(CLI::Range(0.0, 1e-3))
      ->capture_default_str();
  cli.add_option("--pole-thinning", o.pole_thinning,
                 "Drop poles inside a larger pole grown by this times the local spacing "
                 "(0 = keep all poles)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cli.add_option("--threads", o.threads, "Worker threads for the noise handling and the poles, in scan2solid also the scans' filter, pose search and registration (0 = all cores; the triangulations run on one; the output is the same for any count)")->capture_default_str();
}

// An option whose value may be left out swallows a file name after it.
std::string placement_hint(const std::string& name) {
  return " (write " + name + "=VALUE, or put " + name + " after the input file)";
}

// The whole of `text` as a number, or nothing.
std::optional<double> whole_number(const std::string& text) {
  std::size_t used = 0;
  double number = 0;
  try {
    number = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size()) return std::nullopt;
  return number;
}

// A factor of an option whose value may be left out: a number, > 0 or >= 0.
CLI::Validator factor_check(const std::string& name, bool zero_allowed) {
  return CLI::Validator(
      [name, zero_allowed](std::string& value) -> std::string {
        const std::optional<double> factor = whole_number(value);
        if (!factor) return "'" + value + "' is not a number" + placement_hint(name);
        if (!std::isfinite(*factor)) return "'" + value + "' is not finite";
        if (zero_allowed ? *factor < 0 : *factor <= 0)
          return "'" + value + "' must be " + (zero_allowed ? "0 or more" : "more than 0");
        return std::string();
      },
      zero_allowed ? "NONNEGATIVE" : "POSITIVE");
}

// --noise VALUE: "auto", or a lambda in [0, 0.99].
void parse_noise(const std::string& value, Options& o) {
  if (value == "auto") {
    o.noise_auto = true;
    return;
  }
  const std::optional<double> lambda = whole_number(value);
  if (!lambda || !(*lambda >= 0.0 && *lambda <= 0.99))
    throw CLI::ValidationError("--noise", "'" + value + "' is not auto or a number in [0, 0.99]" +
                                              placement_hint("--noise"));
  o.noise_auto = false;
  o.noise_lambda = *lambda;
}

void parse_normals(const std::string& value, Options& o) {
  try {
    o.normal_use = normal_use_from_name(value);
  } catch (const Error& e) {
    throw CLI::ValidationError("--normals", e.what());
  }
}

// An option whose value may be left out: alone it means `alone`.
// CLI11 shows default_str as the default, which here is the value taken
// alone: `shown` says what holds when the option is not given at all.
CLI::Option* add_optional_value(CLI::App& cli, const char* name, double& field, const char* alone,
                                const std::string& shown, const char* help_before, const char* help_after) {
  return cli.add_option(name, field, std::string(help_before) + alone + help_after)
      ->expected(0, 1)
      ->default_str(alone)
      ->option_text(shown);
}

void add_practical_options(CLI::App& cli, Options& o) {
  cli.add_option_function<std::string>(
         "--noise", [&o](const std::string& value) { parse_noise(value, o); },
         std::string("Noise handling: auto (measured from the samples: nothing on clean ones, "
                     "else the test, outlier removal and smoothing as the level calls for), "
                     "0 (off), or LAMBDA: the skinnyness test of §6.1 with LAMBDA, the estimate "
                     "of r' (alone: ") +
             kDefaultLambda +
             "), and --outliers 4 --smooth 48 unless given; write --noise=L before "
             "positional arguments")
      ->expected(0, 1)
      ->default_str(kDefaultLambda)
      ->option_text("auto|0|LAMBDA (default: auto)");
  cli.add_option("--outliers", o.outlier_factor,
                 "Drop samples whose RMS distance to their 24 nearest exceeds F x the average "
                 "spacing (0 = off)")
      ->check(CLI::Range(0.0, 1e6));
  cli.add_option("--smooth", o.smoothing_neighbors,
                 "Move every sample onto a jet fitted to its K nearest samples, twice "
                 "(0 = off; else 6 to 1000)");
  cli.add_flag("--sharp", o.sharp_corners,
               "Sharp corners (§6.2): a sample failing the noise test loses both poles, one "
               "whose poles got one label its second (the test with LAMBDA 0.1 unless "
               "--noise=L is given; no smoothing)");
  add_optional_value(cli, "--holes", o.hole_factor, kDefaultHoleFactor, "[FACTOR] (default: off)",
                     "Leave holes (§7.1) where deeply intersecting inner and outer balls exceed "
                     "FACTOR x the sample spacing (alone: ",
                     ")")
      ->check(factor_check("--holes", false));
  cli.add_option_function<std::string>(
         "--normals", [&o](const std::string& value) { parse_normals(value, o); },
         "The input's oriented normals as labeling evidence: auto (used when they agree with "
         "the labeling, flipped when they point inward, else ignored), on, off")
      ->default_str("auto");
  cli.add_flag("!--no-settle-labels", o.settle_labels,
               "Keep the labels of Fig. 8 as they fall, without letting each pole take the "
               "label its neighbours' evidence votes for (default: settled)");
  add_optional_value(cli, "--handles", o.handle_factor, kDefaultHandleFactor,
                     std::string("[FACTOR] (default: ") + kDefaultHandleFactor + ")",
                     "Remove handles of the solid whose thinnest cut is below FACTOR x the "
                     "sample spacing (alone: ",
                     "; 0 = off)")
      ->check(factor_check("--handles", true));
  cli.add_option("--min-component", o.min_component_volume,
                 "Remove pieces of the solid whose volume is below F x the largest piece's "
                 "(0 = keep every piece)")
      ->check(CLI::Range(0.0, 0.999999))
      ->capture_default_str();
  cli.add_flag("--keep-voids", o.keep_voids,
               "Keep empty voids enclosed by the solid (default: filled)");
  cli.add_flag("--locate-handles,!--no-locate-handles", o.locate_handles,
               "Find where each handle and tunnel the solid keeps is thinnest (summary, --json)")
      ->capture_default_str();
  cli.add_flag("!--keep-self-intersections", o.repair_self_intersections,
               "Skip the repair of crossing or touching triangles of the written crust "
               "(default: repaired)");
  cli.add_option("--offset", o.offset,
                 "Offset surface (§7.2) at this signed distance, negative = inward");
  cli.add_option("--simplify", o.simplify_epsilon,
                 "Medial axis simplification (§7.3): remove balls unstable under noise EPS")
      ->check(CLI::PositiveNumber);
  cli.add_option("--delta", o.simplify_delta,
                 "With --simplify: remove balls within DELTA of a larger one (default EPS/4)")
      ->check(CLI::NonNegativeNumber);
}

}  // namespace

void add_algorithm_options(CLI::App& cli, Options& options) {
  add_basic_options(cli, options);
  add_practical_options(cli, options);
}

void finish_algorithm_options(const CLI::App& cli, Options& o) {
  if (o.sharp_corners && (cli.count("--noise") == 0 || o.noise_auto)) o.noise_lambda = kSharpLambda;
  // Outliers or smoothing asked for by name: the user's choice, not the estimate's.
  if (cli.count("--outliers") > 0 || cli.count("--smooth") > 0) o.noise_auto = o.noise_auto && cli.count("--noise") > 0;
  if (cli.count("--noise") > 0 && !o.noise_auto && o.noise_lambda > 0) {
    Options noisy = o;
    enable_noise_handling(noisy, o.noise_lambda);
    if (cli.count("--outliers") == 0) o.outlier_factor = noisy.outlier_factor;
    if (cli.count("--smooth") == 0) o.smoothing_neighbors = noisy.smoothing_neighbors;
  }
  if (o.simplify_epsilon > 0 && cli.count("--delta") == 0) o.simplify_delta = o.simplify_epsilon / 4;
  validate(o);  // before any input is read: a bad combination is one line, no work
}

}  // namespace powercrust::app
