// #fopen, #read, #write, #fclose ("File I/O Directives", POV-Ray 3.7
// documentation 3.3.1.6). A scene may only touch files in its own folder
// and in the output folder: a scene file is data from anywhere, and must
// not be able to read or overwrite the user's other files.

#include "evaluator.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace vermeer::lang {

namespace {

std::string format_float(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::filesystem::path Evaluator::confined_path(const std::string& name, bool writing, const SourceLocation& where) {
  const std::filesystem::path wanted(name);
  const std::filesystem::path& out = options_.output_folder;
  std::vector<std::filesystem::path> candidates;
  if (wanted.is_absolute()) {
    candidates.push_back(wanted);
  } else {
    // Written files go to the output folder when there is one; files are
    // read from there first (the scene may have written them), then from
    // the scene's folder.
    if (!out.empty()) candidates.push_back(out / wanted);
    if (!writing || out.empty()) candidates.push_back(scene_folder_.empty() ? wanted : scene_folder_ / wanted);
  }
  std::error_code ec;
  for (const auto& c : candidates) {
    if (!SourceFiles::inside_folder(c, scene_folder_.empty() ? std::filesystem::current_path(ec) : scene_folder_) &&
        !SourceFiles::inside_folder(c, out))
      continue;
    if (writing || std::filesystem::exists(c, ec)) return c;
  }
  for (const auto& c : candidates)
    if (SourceFiles::inside_folder(c, scene_folder_.empty() ? std::filesystem::current_path(ec) : scene_folder_) || SourceFiles::inside_folder(c, out))
      reporter_.fail(where, "cannot open '" + name + "' for reading");
  reporter_.fail(where, "'" + name + "' is outside the scene's folder and the output folder; " +
                            "#fopen may only use files there");
}

Evaluator::OpenFile& Evaluator::open_file(const ast::Directive& d) {
  const Symbol* s = lookup(d.name);
  const Value* v = s ? std::get_if<Value>(s) : nullptr;
  const FileValue* f = v ? std::get_if<FileValue>(v) : nullptr;
  if (!f) reporter_.fail(d.where, "'" + d.name + "' is not an open file");
  auto it = files_open_.find(f->id);
  if (it == files_open_.end()) reporter_.fail(d.where, "file '" + d.name + "' is closed");
  return *it->second;
}

void Evaluator::fopen(const ast::Directive& d) {
  const std::string name = eval_string(d.exprs.at(0), "#fopen");
  const std::string& mode = d.params.at(0);
  const bool writing = mode != "read";
  const auto path = confined_path(name, writing, d.exprs[0].where);
  auto file = std::make_unique<OpenFile>();
  file->writing = writing;
  file->name = name;
  const auto flags = mode == "read" ? std::ios::in : mode == "write" ? std::ios::out | std::ios::trunc : std::ios::out | std::ios::app;
  file->stream.open(path, flags | std::ios::binary);
  if (!file->stream) reporter_.fail(d.exprs[0].where, "cannot open '" + name + "' for " + (writing ? "writing" : "reading"));
  const int id = next_file_++;
  files_open_[id] = std::move(file);
  declare(d.name, Value{FileValue{id}}, false);
}

void Evaluator::fclose(const ast::Directive& d) {
  const Symbol* s = lookup(d.name);
  const Value* v = s ? std::get_if<Value>(s) : nullptr;
  // Closing a file that reached its end (and so is undefined) is fine.
  if (!v) return;
  if (const FileValue* f = std::get_if<FileValue>(v)) files_open_.erase(f->id);
  undefine(d.name);
}

void Evaluator::write(const ast::Directive& d) {
  OpenFile& f = open_file(d);
  if (!f.writing) reporter_.fail(d.where, "file '" + d.name + "' was opened for reading");
  for (const auto& e : d.exprs) {
    const Value v = eval(e);
    if (const auto* s = std::get_if<std::string>(&v)) f.stream << *s;
    else if (const double* x = std::get_if<double>(&v)) f.stream << format_float(*x);
    else if (const auto* vec = std::get_if<Vector>(&v)) {
      f.stream << '<';
      for (int i = 0; i < vec->size; ++i) f.stream << (i ? "," : "") << format_float(vec->c[static_cast<std::size_t>(i)]);
      f.stream << '>';
    } else if (const auto* c = std::get_if<Color5>(&v)) {
      f.stream << "rgbft <" << format_float(c->red) << ',' << format_float(c->green) << ',' << format_float(c->blue)
               << ',' << format_float(c->filter) << ',' << format_float(c->transmit) << '>';
    } else {
      reporter_.fail(e.where, "cannot #write " + type_name(v));
    }
  }
  if (!f.stream) reporter_.fail(d.where, "writing to '" + f.name + "' failed");
}

void Evaluator::read(const ast::Directive& d) {
  // Values in the file are floats, vectors <a, b, c> and strings "...",
  // separated by commas. At the end of the file the handle becomes
  // undefined (the documented way to end a read loop: #while (defined(F))).
  OpenFile& f = open_file(d);
  if (f.writing) reporter_.fail(d.where, "file '" + d.name + "' was opened for writing");
  std::istream& in = f.stream;
  auto skip = [&] {
    while (true) {
      const int c = in.peek();
      if (c == EOF) return;
      if (std::isspace(c) || c == ',') { in.get(); continue; }
      return;
    }
  };
  auto number = [&](double& out) {
    skip();
    std::string text;
    while (true) {
      const int c = in.peek();
      if (c == EOF || !(std::isdigit(c) || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')) break;
      text += static_cast<char>(in.get());
    }
    if (text.empty()) return false;
    char* end = nullptr;
    out = std::strtod(text.c_str(), &end);
    return end && *end == '\0';
  };
  for (const auto& target : d.params) {
    skip();
    const int c = in.peek();
    if (c == EOF) {
      fclose(d);
      return;
    }
    Value value;
    if (c == '"') {
      in.get();
      std::string s;
      for (int ch = in.get(); ch != EOF && ch != '"'; ch = in.get()) s += static_cast<char>(ch);
      value = s;
    } else if (c == '<') {
      in.get();
      Vector v;
      v.size = 0;
      while (true) {
        skip();
        if (in.peek() == '>') { in.get(); break; }
        double x;
        if (v.size >= 5 || !number(x)) reporter_.fail(d.where, "'" + f.name + "' holds a malformed vector");
        v.c[static_cast<std::size_t>(v.size++)] = x;
      }
      if (v.size < 2) reporter_.fail(d.where, "'" + f.name + "' holds a vector of fewer than 2 components");
      value = v;
    } else {
      double x;
      if (!number(x)) reporter_.fail(d.where, "'" + f.name + "' holds something that is not a float, vector or string");
      value = x;
    }
    declare(target, std::move(value), false);
  }
}

}  // namespace vermeer::lang
