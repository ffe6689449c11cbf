#include <vermeer/lang/reference.hpp>

#include "keywords.hpp"

#include <map>
#include <vector>

namespace vermeer::lang {
namespace {

const char* status_word(KeywordStatus s) {
  switch (s) {
    case KeywordStatus::Works: return "works";
    case KeywordStatus::Partial: return "partial";
    case KeywordStatus::ParsedOnly: return "parsed only";
  }
  return "";
}

}  // namespace

std::string language_reference_markdown(const PluginCatalog* plugins) {
  std::string out =
      "# The scene language: what works\n\n"
      "Generated from the keyword table (`lang/src/keywords.cpp`) and the built-in plugins'\n"
      "declarations by `build/lang/vermeer_language_reference build/plugins > docs/language.md`;\n"
      "a test fails when this file differs from what the code says.\n\n"
      "Every reserved word of POV-Ray 3.7 parses and evaluates. Its status says how far the\n"
      "renderer gets with it:\n\n"
      "- **works**: evaluated and rendered as POV-Ray does;\n"
      "- **partial**: evaluated, rendered in part (the note says how);\n"
      "- **parsed only**: evaluated, then reported once per kind as `not rendered yet` (with its\n"
      "  first position and the number of uses) and left out; the render goes on.\n\n"
      "The language itself: line and nested block comments; numbers in every form; strings with\n"
      "escapes; expressions with POV-Ray's precedence and promotions (floats, vectors of 2 to 5\n"
      "components, colours, strings, `?:`, comparisons, `&` and `|`, dot access); macros with\n"
      "parameters passed by reference when they are identifiers, recursion and `#local`;\n"
      "POV-Ray's `#declare`/`#local` scoping; arrays of any dimension with initialisers; splines;\n"
      "user functions; every declared value kind, copied on use and modifiable. Commas are\n"
      "optional where POV-Ray's parser makes them so. Directives work on tokens as in POV-Ray:\n"
      "a conditional may open or close a block (`#if (M) merge { #else union { #end ... }`, as\n"
      "shapes.inc writes it), except inside a `#while` or `#for` loop, and a light source inside\n"
      "a CSG or placed with `object { Light }` moves with it. `trace` and `inside` are exact over\n"
      "CSG. Errors are `file:line:column: error:`\n"
      "with the source line, a caret and the include and macro stack; include depth, macro\n"
      "depth, loop iterations, nesting and parse time have limits (`--max-include-depth`,\n"
      "`--max-macro-depth`, `--max-loop-iterations`, `--max-nesting`, `--max-parse-seconds`).\n\n"
      "How many of POV-Ray's example scenes load is measured in "
      "[language-corpus.md](language-corpus.md).\n";
  // A keyword may name plugins of several kinds (`cylinder`: a primitive
  // and a camera).
  std::map<std::string, std::string> provided;
  if (plugins)
    for (const auto& p : plugins->plugins) {
      std::string& note = provided[p.keyword];
      note += std::string(note.empty() ? "" : "; ") + "the `" + p.keyword + "` " + to_string(p.kind) + " plugin";
    }
  std::vector<std::string> groups;
  std::map<std::string, std::vector<const KeywordInfo*>> by_group;
  for (const auto& k : language_keywords()) {
    if (!by_group.count(k.group)) groups.push_back(k.group);
    by_group[k.group].push_back(&k);
  }
  for (const auto& g : groups) {
    out += "\n## " + g + "\n\n| keyword | status | note |\n| --- | --- | --- |\n";
    for (const KeywordInfo* k : by_group[g]) {
      std::string status = status_word(k->status);
      std::string note = k->note;
      if (auto it = provided.find(k->word); it != provided.end()) {
        status = "works";
        note = it->second;
      }
      out += "| `" + k->word + "` | " + status + " | " + note + " |\n";
    }
  }
  if (plugins) {
    std::string extra;
    for (const auto& p : plugins->plugins) {
      bool listed = false;
      for (const auto& k : language_keywords()) listed = listed || k.word == p.keyword;
      if (!listed) extra += "| `" + p.keyword + "` | works | the `" + p.keyword + "` " + to_string(p.kind) + " plugin |\n";
    }
    if (!extra.empty()) out += "\n## Keywords added by plugins\n\n| keyword | status | note |\n| --- | --- | --- |\n" + extra;
  }
  return out;
}

}  // namespace vermeer::lang
