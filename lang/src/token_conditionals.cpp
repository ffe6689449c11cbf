#include "token_conditionals.hpp"

#include <cctype>

namespace vermeer::lang {
namespace {

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool opens_nesting(std::string_view w) {
  return w == "if" || w == "ifdef" || w == "ifndef" || w == "switch" || w == "while" || w == "for" ||
         w == "macro";
}

/// A walk over the text that steps over strings and comments as units,
/// so braces and '#' inside them are not seen.
class Walk {
 public:
  Walk(std::string_view text, std::size_t at) : t_(text), i_(at) {}
  std::size_t at() const { return i_; }
  bool done() const { return i_ >= t_.size(); }
  char peek() const { return t_[i_]; }
  void to(std::size_t i) { i_ = i; }

  /// Steps over a string or a comment at the cursor; false when neither.
  bool skip_string_or_comment() {
    const std::size_t n = t_.size();
    if (t_[i_] == '"') {
      ++i_;
      while (i_ < n && t_[i_] != '"' && t_[i_] != '\n') i_ += (t_[i_] == '\\' && i_ + 1 < n) ? 2 : 1;
      if (i_ < n && t_[i_] == '"') ++i_;
      return true;
    }
    if (t_[i_] != '/' || i_ + 1 >= n) return false;
    if (t_[i_ + 1] == '/') {
      while (i_ < n && t_[i_] != '\n') ++i_;
      return true;
    }
    if (t_[i_ + 1] == '*') {
      // Block comments nest ("Comments", 3.2.1.3).
      long depth = 0;
      while (i_ < n) {
        if (i_ + 1 < n && t_[i_] == '/' && t_[i_ + 1] == '*') { ++depth; i_ += 2; }
        else if (i_ + 1 < n && t_[i_] == '*' && t_[i_ + 1] == '/') { i_ += 2; if (--depth == 0) break; }
        else ++i_;
      }
      return true;
    }
    return false;
  }

  /// At a '#': the directive's word; the cursor moves past it.
  std::string_view directive_word() {
    std::size_t k = i_ + 1;
    while (k < t_.size() && (t_[k] == ' ' || t_[k] == '\t')) ++k;
    const std::size_t w = k;
    while (k < t_.size() && word_char(t_[k])) ++k;
    i_ = k;
    return t_.substr(w, k - w);
  }

  /// After a directive word: past its parenthesised head `( ... )`, or
  /// false when no '(' follows.
  bool skip_head() {
    while (!done()) {
      const char c = peek();
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n') { ++i_; continue; }
      if (skip_string_or_comment()) continue;
      break;
    }
    if (done() || peek() != '(') return false;
    long depth = 0;
    while (!done()) {
      if (skip_string_or_comment()) continue;
      const char c = peek();
      ++i_;
      if (c == '(') ++depth;
      else if (c == ')' && --depth == 0) return true;
    }
    return false;
  }

 private:
  std::string_view t_;
  std::size_t i_;
};

}  // namespace

bool ConditionalLayout::unbalanced() const {
  for (const auto& c : clauses)
    if (!c.balanced) return true;
  return false;
}

std::optional<ConditionalLayout> scan_conditional(std::string_view text, std::size_t at) {
  if (at >= text.size() || text[at] != '#') return std::nullopt;
  Walk walk(text, at);
  const std::string_view word = walk.directive_word();
  ConditionalLayout layout;
  using K = ConditionalLayout::Kind;
  if (word == "if") layout.kind = K::If;
  else if (word == "ifdef") layout.kind = K::Ifdef;
  else if (word == "ifndef") layout.kind = K::Ifndef;
  else if (word == "switch") layout.kind = K::Switch;
  else return std::nullopt;
  if (!walk.skip_head()) return std::nullopt;
  layout.begin = at;

  ConditionalLayout::Clause clause;
  clause.head = at;
  clause.body_begin = walk.at();
  long braces = 0;
  bool dipped = false;
  long nesting = 0;
  auto close_clause = [&](std::size_t end) {
    clause.body_end = end;
    clause.balanced = braces == 0 && !dipped;
    layout.clauses.push_back(clause);
    braces = 0;
    dipped = false;
  };
  while (!walk.done()) {
    if (walk.skip_string_or_comment()) continue;
    const char c = walk.peek();
    if (c == '{' || c == '}') {
      braces += c == '{' ? 1 : -1;
      if (braces < 0) dipped = true;
      walk.to(walk.at() + 1);
      continue;
    }
    if (c != '#') {
      walk.to(walk.at() + 1);
      continue;
    }
    const std::size_t hash = walk.at();
    const std::string_view w = walk.directive_word();
    if (opens_nesting(w)) {
      ++nesting;
      continue;
    }
    if (w == "end") {
      if (nesting > 0) { --nesting; continue; }
      close_clause(hash);
      layout.end = walk.at();
      return layout;
    }
    if (nesting > 0) continue;
    const bool is_switch = layout.kind == K::Switch;
    if (is_switch && w == "break") {
      if (clause.break_at == kNoOffset) clause.break_at = hash;
      continue;
    }
    const bool headed = (w == "elseif" && layout.kind == K::If) || (is_switch && (w == "case" || w == "range"));
    if (!headed && w != "else") continue;
    close_clause(hash);
    clause = {};
    clause.head = hash;
    if (headed && !walk.skip_head()) return std::nullopt;
    clause.body_begin = walk.at();
  }
  return std::nullopt;  // no #end: the grammar reports it
}

std::vector<OpenDirective> open_directives(std::string_view text, std::size_t offset) {
  std::vector<OpenDirective> open;
  Walk walk(text, 0);
  while (!walk.done() && walk.at() < offset) {
    if (walk.skip_string_or_comment()) continue;
    if (walk.peek() != '#') {
      walk.to(walk.at() + 1);
      continue;
    }
    const std::size_t hash = walk.at();
    const std::string_view w = walk.directive_word();
    if (opens_nesting(w)) open.push_back({std::string(w), hash});
    else if (w == "end" && !open.empty()) open.pop_back();
  }
  return open;
}

void blank(std::string& text, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end && i < text.size(); ++i)
    if (text[i] != '\n' && text[i] != '\r') text[i] = ' ';
}

std::pair<std::size_t, std::size_t> position_at(std::string_view text, std::size_t offset, std::size_t line,
                                                std::size_t column) {
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') { ++line; column = 1; }
    else ++column;
  }
  return {line, column};
}

}  // namespace vermeer::lang
