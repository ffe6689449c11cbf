#pragma once
// The reserved words of the scene language. POV-Ray's keywords are reserved
// (POV-Ray 3.7 documentation, "Reserved Keywords"); plugins add more at run
// time, so the table is data the grammar consults, not part of the grammar.
// Each word also carries how far Vermeer gets with it (works / partial /
// parsed only): docs/language.md is generated from this table.

#include <vermeer/plugin_declaration.hpp>

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace vermeer::lang {

/// What a reserved word does where it appears. Expression words start an
/// expression; statement words start a block or a keyword item.
enum class WordKind {
  None,            ///< not reserved: an identifier
  Statement,       ///< sphere, pigment, phong, translate, a plugin's parameter...
  Constant,        ///< x y z pi true clock version ...
  Function,        ///< sin, vlength, concat ...
  ColorWord,       ///< color, colour
  ColorPrefix,     ///< rgb rgbf rgbt rgbft srgb...
  ColorComponent,  ///< red green blue filter transmit
  Directive,       ///< declare, include, ... (only after '#'); reserved
  Array,           ///< array
};

enum class KeywordStatus {
  Works,       ///< evaluated and rendered as POV-Ray does
  Partial,     ///< evaluated; rendered in part (the note says how)
  ParsedOnly,  ///< parsed and evaluated; "not rendered yet" when used
};

struct KeywordInfo {
  std::string word;
  WordKind kind = WordKind::Statement;
  KeywordStatus status = KeywordStatus::ParsedOnly;
  std::string group;  ///< section of docs/language.md
  std::string note;
};

/// Every reserved word of POV-Ray 3.7 (and Vermeer's constants), with its
/// kind and status, in the order docs/language.md lists them.
const std::vector<KeywordInfo>& language_keywords();

class KeywordTable {
 public:
  /// The static language keywords and, when given, each plugin's keyword
  /// and named parameters.
  explicit KeywordTable(const PluginCatalog* plugins = nullptr);

  WordKind kind(std::string_view word) const {
    auto it = words_.find(std::string(word));
    return it == words_.end() ? WordKind::None : it->second;
  }
  void add(const std::string& word, WordKind kind) { words_.emplace(word, kind); }

 private:
  std::unordered_map<std::string, WordKind> words_;
};

}  // namespace vermeer::lang
