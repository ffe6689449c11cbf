#pragma once
// POV-Ray 3.7's command-line switches and INI options ("Command-line and
// INI-File Options" in the POV-Ray 3.7 documentation), mapped onto a
// RenderRequest so that `vermeer` is a drop-in for `povray`.

#include "render_request.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace vermeer::cli {

/// A switch or ini setting that cannot be understood: a usage error.
class OptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One `+X…`/`-X…` switch, e.g. "+W640", "-A", "+A0.3", "+FN16".
void apply_switch(const std::string& argument, RenderRequest& request);

/// One INI setting, e.g. ("Width", "640"); names are case-insensitive.
void apply_ini_setting(const std::string& name, const std::string& value, RenderRequest& request);

/// An INI file: `Name=Value` lines, `;` comments, `[section]` headers.
void read_ini_file(const std::filesystem::path& file, RenderRequest& request);

/// Every argument of POV-Ray's form: switches, `Name=Value` settings,
/// `.ini` files and the scene file (a bare name ending other than .ini).
void apply_povray_arguments(const std::vector<std::string>& arguments, RenderRequest& request);

}  // namespace vermeer::cli
