// Implemented in src/registry/.
// One entry point for every boundary detector brink has: a Method enum, one options type per method,
// named parameters (for command lines and Python keyword arguments), a common result, and compare(),
// the paper's Table 2 as a library call.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "brink/exact.hpp"
#include "brink/methods.hpp"
#include "brink/metrics.hpp"
#include "brink/options.hpp"
#include "brink/points.hpp"
#include "brink/result.hpp"

namespace brink {

// The detectors, in the order compare() lists them.
enum class Method {
  hpr,       // hidden point removal, Sandim et al. 2016 (DetectOptions)
  exact,     // the exact rho-boundary, the ground truth (ExactOptions)
  muller,    // Müller et al. 2003 colour-field gradient (MullerOptions)
  he,        // He et al. 2012 centre-of-mass offset and density (HeOptions)
  orthmann,  // Orthmann et al. 2013 surface area (OrthmannOptions)
  marrone,   // Marrone et al. 2010 eigenvalue and scan region (MarroneOptions)
};

// The options of one method: the alternative's position is the Method's value.
using MethodOptions =
    std::variant<DetectOptions, ExactOptions, MullerOptions, HeOptions, OrthmannOptions, MarroneOptions>;

// Every method, in enum order.
std::span<const Method> all_methods();

// The method's name as the CLI and Python spell it: "hpr", "exact", "muller", "he", "orthmann", "marrone".
std::string_view method_name(Method method);

// One line saying what the method is (for --help and docstrings).
std::string_view method_summary(Method method);

// Reads a method name, ignoring case. Throws InputError naming the word and listing the valid names.
Method parse_method(std::string_view name);

// The method that `options` configures.
Method method_of(const MethodOptions& options);

// The options of `method` for sampling radius rho (data length unit), in the paper's comparison
// convention: HPR and exact take rho itself; He, Orthmann and Marrone take the smoothing length
// h = rho (support 2h = 2rho, the cavity neighbourhood of HPR); Müller's poly6 takes its support
// h = 2 rho. Every other field keeps its documented default. threads: 0 = all cores.
MethodOptions default_options(Method method, double rho, int threads = 0);

// A value given to a named parameter: numbers, flags (true/false) and choices (a word).
using ParameterValue = std::variant<double, bool, std::string>;

// A tunable field of a method's options, by the name the CLI (--param METHOD.NAME=VALUE) and Python
// (keyword arguments) use.
struct ParameterInfo {
  enum class Kind { number, integer, flag, choice };
  std::string name;  // e.g. "gradient_threshold"
  Kind kind = Kind::number;
  std::vector<std::string> choices;  // for Kind::choice
  std::string description;           // with its unit
};

// The named parameters of a method, in the order its options struct declares them. Every method has
// "threads"; HPR and exact have "rho"; the kernel methods "h".
std::span<const ParameterInfo> parameters(Method method);

// Sets one named parameter. Throws InputError for an unknown name (the message lists the method's
// names), a value of the wrong kind (a word for a number, a fraction for an integer) or an unknown
// choice. Ranges are checked by validate().
void set_parameter(MethodOptions& options, std::string_view name, const ParameterValue& value);

// The current value of a named parameter (numbers as double, integers too).
ParameterValue get_parameter(const MethodOptions& options, std::string_view name);

// Throws InputError when an option is out of range; the message starts with the method's name and
// names the option and its value, e.g. "hpr: gamma must be a finite number > 1 (got 0.5)".
void validate(const MethodOptions& options);

// Wall-clock seconds of one stage of a method.
struct StageTime {
  std::string name;  // "grid", "viewpoints", "visibility" for HPR; "total" for a one-stage method
  double seconds = 0.0;
};

// What every method returns.
struct MethodResult {
  Method method = Method::hpr;
  std::vector<std::uint8_t> is_boundary;  // one flag per particle, input order: 1 boundary, 0 interior
  std::size_t particle_count = 0;
  std::size_t boundary_count = 0;
  // HPR only (empty / 0 for the others): the viewpoints, when DetectOptions::keep_viewpoints.
  std::vector<Viewpoint> viewpoints;
  std::size_t viewpoint_count = 0;
  std::size_t cavity_viewpoint_count = 0;
  std::vector<StageTime> stages;  // in pipeline order
  double seconds = 0.0;           // the whole call
};

// Runs the method `options` configures on one frame. `coordinates` holds the positions interleaved,
// dim values per particle (x0 y0 [z0] x1 ...), dim 2 or 3. Throws InputError for a wrong dimension, a
// coordinate count that is not a multiple of dim, a NaN or infinite coordinate (the message gives
// the particle index), more than 2^32 - 2 particles, or an option out of range; every message starts
// with the method's name.
MethodResult find_boundary(std::span<const double> coordinates, int dim, const MethodOptions& options);

// The same for positions checked once by check_points() (brink/points.hpp), e.g. by a caller that
// runs more stages on the same frame: they are not checked again; the options are.
MethodResult find_boundary(const ValidatedPoints& points, const MethodOptions& options);

// find_boundary() for the frames of a simulation: keeps an HPR Detector, and so its buffers, between
// calls (see Detector); the other methods allocate per call. Not safe to share between threads (each call
// parallelises internally).
class BoundaryFinder {
 public:
  BoundaryFinder();
  ~BoundaryFinder();
  BoundaryFinder(BoundaryFinder&&) noexcept;
  BoundaryFinder& operator=(BoundaryFinder&&) noexcept;

  MethodResult run(std::span<const double> coordinates, int dim, const MethodOptions& options);
  MethodResult run(const ValidatedPoints& points, const MethodOptions& options);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// One method's score against the exact rho-boundary.
struct MethodScore {
  Method method = Method::hpr;
  ClassificationCounts counts;
  std::size_t boundary_count = 0;
  double seconds = 0.0;  // the method's own run
};

struct Comparison {
  std::vector<std::uint8_t> truth;  // the exact rho-boundary
  double truth_seconds = 0.0;
  std::vector<MethodScore> scores;  // in the order the methods were given
};

// Computes the exact rho-boundary once and scores each configured method against it (the paper's
// Table 2). `truth_options` gives rho (and threads) of the ground truth. Throws as find_boundary().
Comparison compare(std::span<const double> coordinates, int dim, const ExactOptions& truth_options,
                   std::span<const MethodOptions> methods);

// The same with every method at its default_options(method, rho, threads).
Comparison compare(std::span<const double> coordinates, int dim, double rho,
                   std::span<const Method> methods = all_methods(), int threads = 0);

}  // namespace brink
