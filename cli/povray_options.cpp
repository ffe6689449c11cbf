#include "povray_options.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>

namespace vermeer::cli {
namespace {

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  const auto end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}
bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

double parse_number(const std::string& text, const std::string& what) {
  double value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end != last || text.empty())
    throw OptionError("invalid number '" + text + "' for " + what);
  return value;
}
int parse_positive_int(const std::string& text, const std::string& what) {
  const double v = parse_number(text, what);
  if (v < 1 || v != static_cast<double>(static_cast<int>(v)) || v > 1 << 20)
    throw OptionError("invalid value '" + text + "' for " + what + ": expected a positive whole number");
  return static_cast<int>(v);
}

/// A whole number, zero and negatives allowed (frame numbers).
int parse_whole(const std::string& text, const std::string& what) {
  const double v = parse_number(text, what);
  if (v != static_cast<double>(static_cast<long long>(v)) || v < -(1 << 30) || v > (1 << 30))
    throw OptionError("invalid value '" + text + "' for " + what + ": expected a whole number");
  return static_cast<int>(v);
}

bool parse_bool(const std::string& text, const std::string& what) {
  const std::string v = lower(trim(text));
  if (v == "on" || v == "true" || v == "yes" || v == "1") return true;
  if (v == "off" || v == "false" || v == "no" || v == "0") return false;
  throw OptionError("invalid boolean '" + text + "' for " + what);
}

std::string unquote(const std::string& text) {
  std::string v = trim(text);
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
  return v;
}

/// +FN, +FN16, +FE, ...: POV-Ray's output file type letters.
void apply_output_type(const std::string& spec, RenderRequest& request) {
  if (spec.empty()) return;  // +F alone: output on, type unchanged
  const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(spec[0])));
  const std::string depth = spec.substr(1);
  switch (letter) {
    case 'N': request.output_type = "png"; break;
    case 'E': request.output_type = "exr"; break;
    case 'T': case 'C': request.output_type = "tga"; break;
    case 'J': request.output_type = "jpg"; break;
    case 'P': request.output_type = "ppm"; break;
    case 'H': request.output_type = "hdr"; break;
    case 'B': request.output_type = "bmp"; break;
    case 'S': request.output_type = "png"; break;  // POV-Ray's "system" format is PNG on Unix
    default: throw OptionError("unknown output file type '" + spec + "'");
  }
  if (!depth.empty()) {
    const int bits = parse_positive_int(depth, "output bit depth");
    if (bits != 8 && bits != 16) {
      request.warnings.push_back("bit depth " + depth + " is not supported; writing 16 bits per channel");
      request.bits_per_channel = bits > 8 ? 16 : 8;
    } else {
      request.bits_per_channel = bits;
    }
  }
}

void unsupported(RenderRequest& request, const std::string& what) {
  request.warnings.push_back(what + " is not supported yet; ignored");
}

}  // namespace

std::filesystem::path output_path(const RenderRequest& request) {
  std::filesystem::path out;
  if (request.output) {
    out = *request.output;
    if (out.has_filename() && !out.has_extension()) out += "." + request.output_type;
    if (!out.has_filename()) out /= request.input.stem().string() + "." + request.output_type;
  } else {
    out = request.input.parent_path() / (request.input.stem().string() + "." + request.output_type);
  }
  return out;
}

void apply_switch(const std::string& argument, RenderRequest& request) {
  if (argument.size() < 2 || (argument[0] != '+' && argument[0] != '-'))
    throw OptionError("not a switch: '" + argument + "'");
  const bool on = argument[0] == '+';
  const std::string body = argument.substr(1);
  const std::string key = upper(body);

  // Longest names first: +WT before +W, +AM before +A, +UA before +U.
  if (starts_with(key, "WT")) {
    if (body.size() > 2) request.threads = parse_positive_int(body.substr(2), "+WT");
    return;
  }
  if (starts_with(key, "WL")) return;  // warning level: ours are always shown
  if (starts_with(key, "AM")) {
    const std::string method = body.substr(2);
    if (method == "2") request.antialias_method = 2;
    else if (method.empty() || method == "1") request.antialias_method = 1;
    else request.warnings.push_back("antialiasing method " + method + " is not supported yet; using method 1");
    return;
  }
  if (starts_with(key, "AG")) { unsupported(request, "antialias gamma (+AG)"); return; }
  if (starts_with(key, "UA")) { request.alpha = on; return; }
  if (starts_with(key, "MV")) { unsupported(request, "+MV (language version)"); return; }
  // Animation ("Animation Options"): the longest names first.
  if (starts_with(key, "KFI")) { request.initial_frame = parse_whole(body.substr(3), "+KFI"); return; }
  if (starts_with(key, "KFF")) { request.final_frame = parse_whole(body.substr(3), "+KFF"); return; }
  if (starts_with(key, "KI")) { request.initial_clock = parse_number(body.substr(2), "+KI"); return; }
  if (starts_with(key, "KF")) { request.final_clock = parse_number(body.substr(2), "+KF"); return; }
  if (starts_with(key, "KC")) { request.cyclic_animation = on; return; }
  if (key == "K" || (starts_with(key, "K") && (std::isdigit(static_cast<unsigned char>(key[1])) || key[1] == '.' ||
                                               key[1] == '-'))) {
    request.clock = key == "K" ? 0.0 : parse_number(body.substr(1), "+K");
    return;
  }
  if (starts_with(key, "SF")) { request.subset_start_frame = parse_number(body.substr(2), "+SF"); return; }
  if (starts_with(key, "EF")) { request.subset_end_frame = parse_number(body.substr(2), "+EF"); return; }
  // Partial output ("Partial Output Options"): rows and columns.
  if (starts_with(key, "SR")) { request.start_row = parse_number(body.substr(2), "+SR"); return; }
  if (starts_with(key, "ER")) { request.end_row = parse_number(body.substr(2), "+ER"); return; }
  if (starts_with(key, "SC")) { request.start_column = parse_number(body.substr(2), "+SC"); return; }
  if (starts_with(key, "EC")) { request.end_column = parse_number(body.substr(2), "+EC"); return; }
  if (starts_with(key, "HI") || starts_with(key, "HT") || starts_with(key, "HN")) {
    unsupported(request, "histogram/header switch " + argument);
    return;
  }
  if (starts_with(key, "GA") || starts_with(key, "GD") || starts_with(key, "GF") || starts_with(key, "GR") ||
      starts_with(key, "GS") || starts_with(key, "GW") || starts_with(key, "GI") || starts_with(key, "GP")) {
    return;  // console stream redirection: our messages go to stderr
  }

  switch (key[0]) {
    case 'I':
      if (body.size() < 2) throw OptionError("+I needs a file name");
      request.input = body.substr(1);
      return;
    case 'O':
      if (body.size() < 2) throw OptionError("+O needs a file name");
      if (body.substr(1) == "-") throw OptionError("writing the image to standard output (+O-) is not supported");
      request.output = body.substr(1);
      return;
    case 'W':
      if (body.size() < 2) throw OptionError("+W needs a width");
      request.width = parse_positive_int(body.substr(1), "+W");
      return;
    case 'H':
      if (body.size() < 2) throw OptionError("+H needs a height");
      request.height = parse_positive_int(body.substr(1), "+H");
      return;
    case 'A':
      request.antialias = on;
      if (body.size() > 1) {
        request.antialias_threshold = parse_number(body.substr(1), "+A threshold");
        if (request.antialias_threshold < 0) throw OptionError("+A threshold must not be negative");
      }
      return;
    case 'R':
      if (body.size() < 2) throw OptionError("+R needs a depth");
      request.antialias_depth = parse_positive_int(body.substr(1), "+R");
      return;
    case 'J':
      request.antialias_jitter = on ? (body.size() > 1 ? parse_number(body.substr(1), "+J amount") : 1.0) : 0.0;
      if (request.antialias_jitter < 0 || request.antialias_jitter > 1)
        throw OptionError("+J amount must be between 0 and 1");
      return;
    case 'F':
      request.write_output = on;
      if (on) apply_output_type(body.substr(1), request);
      return;
    case 'L':
      if (body.size() < 2) throw OptionError("+L needs a folder");
      request.library_paths.emplace_back(body.substr(1));
      return;
    case 'D':  // display: we never open a window
    case 'V':  // verbose
    case 'P':  // pause when done
    case 'X':  // abort on key press
      return;
    case 'Q':
      unsupported(request, "render quality (" + argument + ")");
      return;
    case 'C':
      // Continue_Trace: resume from the state an interrupted render left.
      request.resume = on;
      return;
    case 'B':
      return;  // output buffer size: irrelevant to us
    case 'M':
      unsupported(request, argument);
      return;
    default:
      break;
  }
  unsupported(request, "switch " + argument);
}

void apply_ini_setting(const std::string& raw_name, const std::string& raw_value, RenderRequest& request) {
  const std::string name = lower(trim(raw_name));
  const std::string value = unquote(raw_value);
  if (name == "input_file_name") request.input = value;
  else if (name == "output_file_name") request.output = value;
  else if (name == "width") request.width = parse_positive_int(value, "Width");
  else if (name == "height") request.height = parse_positive_int(value, "Height");
  else if (name == "antialias") request.antialias = parse_bool(value, "Antialias");
  else if (name == "antialias_threshold") request.antialias_threshold = parse_number(value, "Antialias_Threshold");
  else if (name == "antialias_depth") request.antialias_depth = parse_positive_int(value, "Antialias_Depth");
  else if (name == "sampling_method") apply_switch("+AM" + value, request);
  else if (name == "jitter") request.antialias_jitter = parse_bool(value, "Jitter") ? 1.0 : 0.0;
  else if (name == "jitter_amount") request.antialias_jitter = parse_number(value, "Jitter_Amount");
  else if (name == "library_path") request.library_paths.emplace_back(value);
  else if (name == "output_file_type") apply_output_type(value, request);
  else if (name == "output_to_file") request.write_output = parse_bool(value, "Output_To_File");
  else if (name == "output_alpha") request.alpha = parse_bool(value, "Output_Alpha");
  else if (name == "bits_per_color") {
    const int bits = parse_positive_int(value, "Bits_Per_Color");
    request.bits_per_channel = bits > 8 ? 16 : 8;
    if (bits != 8 && bits != 16) request.warnings.push_back("Bits_Per_Color=" + value + " is not supported; writing " + std::to_string(request.bits_per_channel) + " bits");
  }
  else if (name == "start_row") request.start_row = parse_number(value, "Start_Row");
  else if (name == "end_row") request.end_row = parse_number(value, "End_Row");
  else if (name == "start_column") request.start_column = parse_number(value, "Start_Column");
  else if (name == "end_column") request.end_column = parse_number(value, "End_Column");
  else if (name == "continue_trace") request.resume = parse_bool(value, "Continue_Trace");
  else if (name == "initial_frame") request.initial_frame = parse_whole(value, "Initial_Frame");
  else if (name == "final_frame") request.final_frame = parse_whole(value, "Final_Frame");
  else if (name == "initial_clock") request.initial_clock = parse_number(value, "Initial_Clock");
  else if (name == "final_clock") request.final_clock = parse_number(value, "Final_Clock");
  else if (name == "subset_start_frame") request.subset_start_frame = parse_number(value, "Subset_Start_Frame");
  else if (name == "subset_end_frame") request.subset_end_frame = parse_number(value, "Subset_End_Frame");
  else if (name == "cyclic_animation") request.cyclic_animation = parse_bool(value, "Cyclic_Animation");
  else if (name == "frame_step") request.frame_step = parse_positive_int(value, "Frame_Step");
  else if (name == "clock") request.clock = parse_number(value, "Clock");
  else if (name == "work_threads") request.threads = parse_positive_int(value, "Work_Threads");
  else if (name == "file_gamma") {
    if (lower(value) == "srgb") request.file_gamma = 0.0;
    else request.file_gamma = parse_number(value, "File_Gamma");
  } else if (name == "declare") {
    const auto eq = value.find('=');
    if (eq == std::string::npos || eq == 0) throw OptionError("Declare needs NAME=FLOAT, got '" + value + "'");
    request.declares.emplace_back(trim(value.substr(0, eq)), parse_number(trim(value.substr(eq + 1)), "Declare"));
  } else if (name == "display" || name == "verbose" || name == "pause_when_done" || name == "test_abort" ||
             name == "test_abort_count" || name == "display_gamma" || name == "warning_level" ||
             name == "all_console" || name == "debug_console" || name == "fatal_console" ||
             name == "render_console" || name == "statistic_console" || name == "warning_console" ||
             name == "bounding" || name == "bounding_threshold") {
    // Accepted: they concern POV-Ray's display, consoles and bounding
    // heuristics, none of which changes the image we write.
  } else {
    unsupported(request, "INI option '" + trim(raw_name) + "'");
  }
}

void read_ini_file(const std::filesystem::path& file, RenderRequest& request) {
  std::ifstream in(file);
  if (!in) throw OptionError("cannot open INI file '" + file.string() + "'");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto comment = line.find(';');
    if (comment != std::string::npos) line.erase(comment);
    line = trim(line);
    if (line.empty() || line.front() == '[') continue;  // sections select animation sets; read them all
    if (line.front() == '+' || line.front() == '-') {
      apply_switch(line, request);
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      throw OptionError(file.string() + ":" + std::to_string(number) + ": expected Name=Value, got '" + line + "'");
    }
    try {
      apply_ini_setting(line.substr(0, eq), line.substr(eq + 1), request);
    } catch (const OptionError& e) {
      throw OptionError(file.string() + ":" + std::to_string(number) + ": " + e.what());
    }
  }
}

void apply_povray_arguments(const std::vector<std::string>& arguments, RenderRequest& request) {
  for (const auto& argument : arguments) {
    if (argument.empty()) continue;
    if ((argument[0] == '+' || argument[0] == '-') && argument.size() > 1) {
      apply_switch(argument, request);
    } else if (const auto eq = argument.find('='); eq != std::string::npos && eq > 0) {
      apply_ini_setting(argument.substr(0, eq), argument.substr(eq + 1), request);
    } else if (lower(std::filesystem::path(argument).extension().string()) == ".ini") {
      read_ini_file(argument, request);
    } else {
      if (!request.input.empty() && request.input != argument)
        throw OptionError("more than one scene file: '" + request.input.string() + "' and '" + argument + "'");
      request.input = argument;
    }
  }
}

}  // namespace vermeer::cli
