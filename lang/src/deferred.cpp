// Conditionals that open or close blocks, resolved at evaluation
// (token_conditionals.hpp): the branch is chosen by the ordinary directive
// rules, then the deferred text is parsed again with the rest of the
// conditional blanked.

#include "evaluator.hpp"
#include "parser.hpp"

namespace vermeer::lang {

Evaluator::Flow Evaluator::run_deferred(const ast::DeferredText& d, Sink& sink) {
  const std::string_view text = d.text;
  auto where_of = [&](std::size_t offset) {
    const auto [line, column] = position_at(text, offset, d.line, d.column);
    return SourceLocation{d.name, static_cast<int>(line), static_cast<int>(column)};
  };
  auto parse = [&](const std::string& source) {
    ParseInput input;
    input.text = source;
    input.name = d.name;
    input.byte = d.byte;
    input.line = d.line;
    input.column = d.column;
    input.file = d.file;
    try {
      return parse_items(input, keywords_, options_.limits.nesting_depth);
    } catch (const ParseFailure& e) {
      reporter_.fail(e.where, e.message);
    }
  };

  // The outermost conditional open where the parser stopped is resolved
  // first: an inner condition may mean something only in the branch the
  // outer one chooses. Inside a loop a branch would have to be chosen
  // anew on every pass, which a text parsed once cannot do.
  std::size_t at = d.trigger;
  for (const auto& open : open_directives(text, d.trigger)) {
    if (open.word == "while" || open.word == "for" || open.word == "macro")
      reporter_.fail(where_of(d.trigger), "a conditional that opens or closes a block inside '#" + open.word +
                                              "' is not supported");
    at = open.at;
    break;
  }
  const auto layout = scan_conditional(text, at);
  if (!layout) reporter_.fail(where_of(at), "internal error: the deferred conditional cannot be read again");

  // Which clause runs: the conditional with its bodies blanked is an
  // ordinary, balanced directive.
  std::string heads(text);
  blank(heads, 0, layout->begin);
  blank(heads, layout->end, heads.size());
  for (const auto& c : layout->clauses) blank(heads, c.body_begin, c.body_end);
  const auto head_items = parse(heads);
  if (head_items->size() != 1 || (*head_items)[0].kind != ast::Item::Kind::Directive)
    reporter_.fail(where_of(at), "internal error: the deferred conditional did not read as one directive");
  const std::size_t chosen = chosen_clause(*(*head_items)[0].directive);

  auto& items = resolved_[{&d, chosen}];
  if (!items) {
    // Keep the chosen body (a #switch's from the matching clause on, up
    // to a #break); blank the rest of the conditional.
    std::vector<std::pair<std::size_t, std::size_t>> keep;
    const bool is_switch = layout->kind == ConditionalLayout::Kind::Switch;
    // A #switch's first layout clause is the text before its first #case.
    const std::size_t first = is_switch ? chosen + 1 : chosen;
    for (std::size_t k = first; chosen != kNoOffset && k < layout->clauses.size(); ++k) {
      const auto& c = layout->clauses[k];
      if (c.break_at != kNoOffset) { keep.emplace_back(c.body_begin, c.break_at); break; }
      keep.emplace_back(c.body_begin, c.body_end);
      if (!is_switch) break;
    }
    std::string source(text);
    std::size_t from = layout->begin;
    for (const auto& [b, e] : keep) {
      blank(source, from, b);
      from = e;
    }
    blank(source, from, layout->end);
    items = parse(source);
  }
  const auto run = items;  // the map may grow while the items run
  return run_items(*run, sink);
}

}  // namespace vermeer::lang
