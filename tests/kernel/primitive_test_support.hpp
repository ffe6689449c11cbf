#pragma once
// Fixtures the primitive plugins' tests share: a sink that keeps every
// crossing, a parameter at a given column (for error positions), and a
// primitive made from its keyword and parameters.
#include "kernel_test_support.hpp"

#include <vermeer/primitive.hpp>

#include <string>
#include <utility>
#include <vector>

namespace vermeer::test {

/// Keeps every crossing all_hits() hands over, with its sense.
struct CollectHits final : HitSink {
  std::vector<SurfaceHit> hits;
  std::vector<bool> entering;
  bool add(const SurfaceHit& h, bool e) noexcept override {
    hits.push_back(h);
    entering.push_back(e);
    return true;
  }
};

/// A parameter written at line 1, `column` of test.pov.
inline Parameter at(const std::string& name, ParameterValue value, int column) {
  Parameter p = param(name, std::move(value));
  p.where = SourceLocation{"test.pov", 1, column};
  return p;
}

/// The primitive `keyword` with `parameters`, from the build tree's plugins.
inline PluginObject<Primitive> primitive(const std::string& keyword, std::vector<Parameter> parameters) {
  return plugins().create_primitive(call(keyword, std::move(parameters)));
}

}  // namespace vermeer::test
