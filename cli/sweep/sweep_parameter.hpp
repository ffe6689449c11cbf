#pragma once
// The accuracy settings `vermeer sweep --vary NAME=V1,V2,...` can vary, how
// each is applied to a scene and its render options, and the setting a step
// beyond the most accurate one (the curve's own reference when no
// --reference image is given). docs/accuracy.md lists them.

#include <vermeer/description/scene.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace vermeer::cli::sweep {

/// A --vary the command refuses, or a setting the scene cannot take (an
/// area-light grid in a scene without area lights); the message says which.
class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One --vary: a parameter and its values, in the order given.
struct Curve {
  std::string parameter;
  std::vector<double> values;
};

/// One render's setting: a parameter at one value.
struct Setting {
  std::string parameter;
  double value = 0;
  bool operator==(const Setting&) const = default;
};

/// The parameter names, each with a line of help (for --help and errors).
struct ParameterHelp {
  const char* name;
  const char* help;
};
const std::vector<ParameterHelp>& parameters();

/// Parses "spp=1,4,16"; throws SweepError naming what is wrong (an unknown
/// parameter, a value that is not a number or out of range, a repeat).
Curve parse_vary(const std::string& text);

/// Sets `setting` in the scene description and the render options (the
/// rest stay as the scene and the command line have them). Throws
/// SweepError when the scene has nothing the setting applies to.
void apply(const Setting& setting, description::Scene& scene, RenderOptions& options);

/// The setting a step beyond the curve's most accurate value, rendered as
/// the curve's reference: four times the samples (the strata's side
/// doubled) for the sampling parameters, twice the area-light grid, blur
/// samples and trace depth, a tenth of the smallest adc_bailout, the exact
/// Fresnel equations. The pixel
/// sampling curves (spp, random, grid) share the jittered one's reference:
/// the same integral, estimated without bias.
Setting reference_setting(const Curve& curve);

/// A value as written: "16", "0.01", "schlick".
std::string value_name(const std::string& parameter, double value);

/// "spp=16", as it names images and CSV rows.
std::string to_string(const Setting& setting);

}  // namespace vermeer::cli::sweep
