// hotbed — what every closure (drag, Nusselt, effective conductivity) has in common.
//
// A closure is a small stateless object: a name (author_year), a citation, the validity range of
// each dimensionless input, its switch points if piecewise, and one function from dimensionless
// inputs to one dimensionless output (declared in the family header). No I/O, no grid, no loop.
//
// Evaluating a closure under a validity policy (strict / warn / clamp) is done at the call
// boundary by closures::ValidityMonitor (closures/evaluate.h); the closures themselves never clip.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hotbed::closures {

/// Declared validity of one dimensionless input (closed interval). Inputs a closure does not
/// list have no declared limit beyond the physical domain (eps in (0, 1], Re >= 0, Pr > 0,
/// ks_over_kg > 0), which is always enforced.
struct InputRange {
  std::string input;  ///< "eps", "Re", "Pr", "ks_over_kg"
  double min, max;
  std::string note{};  ///< where the range comes from
};

/// A point where a piecewise closure switches branch (a test reports the jump there).
struct SwitchPoint {
  std::string input;  ///< which input switches ("eps", "Re")
  double value;
  std::string note;   ///< e.g. "Ergun below, Wen-Yu above"
};

class Closure {
 public:
  virtual ~Closure() = default;
  virtual std::string name() const = 0;        ///< author_year, e.g. "beetstra_2007"
  virtual std::string citation() const = 0;    ///< authors, title/journal, year, DOI
  virtual std::string definition() const = 0;  ///< the formula and its Re definition, one line
  virtual std::vector<InputRange> validity() const = 0;
  virtual std::vector<SwitchPoint> switch_points() const { return {}; }
  /// The value this closure claims in the dilute single-particle limit eps -> 1, Re -> 0
  /// (drag: Stokes, F = 1; Nusselt: pure conduction, Nu = 2; conductivity: pure gas, 1), or
  /// nothing if it makes no such claim. A property test checks every claim.
  virtual std::optional<double> single_particle_limit() const { return std::nullopt; }
};

/// What happens when an input is outside a closure's declared validity.
///  strict: throw InputError; warn: evaluate anyway, warn once per closure and count;
///  clamp: evaluate at the nearest valid input (only when asked), counted and reported.
enum class ValidityPolicy { strict, warn, clamp };
ValidityPolicy parse_validity_policy(const std::string& name);  ///< throws InputError
/// The one default closure-validity policy of every subcommand and of the scene key
/// closures.validity_policy: warn (evaluate, warn once per closure on stderr, count).
inline constexpr const char* kDefaultValidityPolicy = "warn";
std::string to_string(ValidityPolicy p);

/// The defaults (paper: Beetstra drag, Gunn Nusselt Eq. 9, Syamlal-Gidaspow conductivity Eq. 7).
inline constexpr const char* kDefaultDrag = "beetstra_2007";
inline constexpr const char* kDefaultNusselt = "gunn_1978";
inline constexpr const char* kDefaultConductivity = "syamlal_gidaspow_1985";

/// One closure family as the command line, the scene keys and the catalogue see it.
struct FamilyInfo {
  std::string key;           ///< "drag", "nusselt", "conductivity"
  std::string title;         ///< "Drag", ...
  std::string output;        ///< the canonical output, one line
  std::string inputs;        ///< e.g. "eps, Re"
  std::string default_name;
  std::vector<std::string> (*names)();                             ///< registered names, sorted
  std::unique_ptr<Closure> (*create)(const std::string& name);    ///< throws InputError
  bool (*contains)(const std::string& name);   ///< a registered name or an alias of one
};

/// The three families, in catalogue order.
const std::vector<FamilyInfo>& families();
/// A family by key; throws InputError listing "drag, nusselt, conductivity".
const FamilyInfo& family(const std::string& key);

/// The closure catalogue as Markdown (docs/closures_catalogue.md is exactly this text).
std::string catalogue_markdown();

/// "[0.4, 0.9]"-style rendering used in messages and the catalogue (shortest round-trip digits).
std::string format_number(double x);
std::string format_range(double lo, double hi);

}  // namespace hotbed::closures
