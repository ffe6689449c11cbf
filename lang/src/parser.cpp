#include "parser.hpp"

#include "errors.hpp"
#include "grammar.hpp"

#include <tao/pegtl/contrib/analyze.hpp>
#include <tao/pegtl/contrib/parse_tree.hpp>

#include <cmath>
#include <cstdlib>

namespace vermeer::lang {
namespace {

namespace g = grammar;
namespace pt = tao::pegtl::parse_tree;
using Node = pt::node;

template <class Rule>
struct selector
    : pt::selector<
          Rule,
          pt::store_content::on<
              g::number, g::string_literal, g::identifier, g::statement_word, g::constant_word,
              g::function_word, g::color_word, g::color_prefix, g::color_component, g::any_word,
              g::unary_operator, g::mul_operator, g::add_operator, g::compare_operator<false>,
              g::compare_operator<true>, g::and_operator, g::or_operator, g::vector_literal,
              g::call_args, g::function_call, g::identifier_use, g::color_expression, g::color_named_item,
              g::color_keyworded, g::color_prefixed, g::color_modifier, g::block, g::keyword_item,
              g::bracket_group, g::value_item, g::d_declare, g::d_local, g::d_undef, g::d_include,
              g::d_version, g::d_if, g::d_ifdef, g::d_ifndef, g::d_switch, g::d_break, g::d_while,
              g::d_for, g::d_macro, g::d_debug, g::d_warning, g::d_error, g::d_default,
              g::elseif_clause, g::else_clause, g::case_clause, g::range_clause, g::switch_else,
              g::macro_body, g::block_body, g::bracket_body, g::directive, g::index_access,
              g::array_literal, g::array_initialiser, g::function_block, g::layered_texture,
              g::texture_layer, g::function_keyword, g::directive_value, g::d_fopen, g::d_fclose,
              g::d_read, g::d_write, g::open_mode, g::literal_run>,
          pt::fold_one::on<g::unary, g::product, g::sum, g::comparison<false>, g::comparison<true>,
                           g::conjunction<false>, g::conjunction<true>, g::disjunction<false>,
                           g::disjunction<true>, g::conditional<false>, g::conditional<true>,
                           g::postfix>> {};

/// The nesting-guarded rules are selected only so that the control sees
/// them (PEGTL's parse tree calls the control's hooks for selected rules);
/// their nodes are transparent: their children move up into the parent.
/// Recursion here is bounded by the nesting limit the parse enforced.
void splice(Node& n) {
  std::vector<std::unique_ptr<Node>> out;
  for (auto& c : n.children) {
    splice(*c);
    if (c->is_type<g::block_body>() || c->is_type<g::bracket_body>() || c->is_type<g::directive>()) {
      for (auto& cc : c->children) out.push_back(std::move(cc));
    } else {
      out.push_back(std::move(c));
    }
  }
  n.children = std::move(out);
}

class Converter {
 public:
  Converter(const ParseInput& input, const ParseContext& context) : input_(input), context_(context) {}

  ast::ItemList items(const Node& n, std::size_t first = 0) const {
    ast::ItemList out;
    for (std::size_t i = first; i < n.children.size(); ++i) out.push_back(item(*n.children[i]));
    return out;
  }

  static bool is_item(const Node& n) {
    return n.is_type<g::block>() || n.is_type<g::function_block>() || n.is_type<g::keyword_item>() || n.is_type<g::bracket_group>() ||
           n.is_type<g::literal_run>() ||
           n.is_type<g::value_item>() || is_directive(n);
  }
  static bool is_directive(const Node& n) {
    return n.is_type<g::d_declare>() || n.is_type<g::d_local>() || n.is_type<g::d_undef>() ||
           n.is_type<g::d_include>() || n.is_type<g::d_version>() || n.is_type<g::d_if>() ||
           n.is_type<g::d_ifdef>() || n.is_type<g::d_ifndef>() || n.is_type<g::d_switch>() ||
           n.is_type<g::d_break>() || n.is_type<g::d_while>() || n.is_type<g::d_for>() ||
           n.is_type<g::d_macro>() || n.is_type<g::d_debug>() || n.is_type<g::d_warning>() ||
           n.is_type<g::d_error>() || n.is_type<g::d_default>() || n.is_type<g::d_fopen>() ||
           n.is_type<g::d_fclose>() || n.is_type<g::d_read>() || n.is_type<g::d_write>();
  }

 private:
  SourceLocation where(const Node& n) const {
    const auto p = n.begin();
    return {input_.name, static_cast<int>(p.line), static_cast<int>(p.column)};
  }
  SourceLocation end_of(const Node& n) const {
    const auto p = n.end();
    return {input_.name, static_cast<int>(p.line), static_cast<int>(p.column)};
  }

  ast::Item item(const Node& n) const {
    ast::Item it;
    it.where = where(n);
    if (n.is_type<g::block>()) {
      it.kind = ast::Item::Kind::Block;
      it.keyword = n.children.at(0)->string();
      it.items = items(n, 1);
    } else if (n.is_type<g::literal_run>()) {
      it.kind = ast::Item::Kind::Literals;
      it.literals = context_.literal_runs.at(static_cast<std::size_t>(n.m_begin.data - input_.text.data()));
    } else if (n.is_type<g::layered_texture>() || n.is_type<g::texture_layer>()) {
      it.kind = ast::Item::Kind::Block;
      it.keyword = n.is_type<g::layered_texture>() ? "#layered" : "texture";
      it.items = items(n);
    } else if (n.is_type<g::function_block>()) {
      it.kind = ast::Item::Kind::Block;
      it.keyword = "function";
      std::size_t i = 0;
      for (; i < n.children.size() && (n.children[i]->is_type<g::identifier>() || n.children[i]->is_type<g::constant_word>()); ++i)
        it.params.push_back(n.children[i]->string());
      // A height_field resolution: the expressions before the body.
      for (; i < n.children.size() && !is_item(*n.children[i]); ++i) it.args.push_back(expr(*n.children[i]));
      it.items = items(n, i);
    } else if (n.is_type<g::keyword_item>()) {
      it.kind = ast::Item::Kind::Keyword;
      it.keyword = n.children.at(0)->string();
      if (n.children.at(0)->is_type<g::function_keyword>()) it.keyword = n.children[0]->children.at(0)->string();
      // A colour component used as a keyword (`filter all 0.5`) looked
      // ahead at the word after it, which left that word's node here.
      for (std::size_t i = 1; i < n.children.size(); ++i)
        if (!n.children[i]->is_type<g::statement_word>()) it.args.push_back(expr(*n.children[i]));
      it.after = end_of(n);
      it.found = g::describe_token(n.m_end.data, input_.text.data() + input_.text.size());
    } else if (n.is_type<g::bracket_group>()) {
      it.kind = ast::Item::Kind::Bracket;
      it.items = items(n);
    } else if (n.is_type<g::value_item>()) {
      it.kind = ast::Item::Kind::Value;
      it.args.push_back(expr(*n.children.at(0)));
    } else {
      it.kind = ast::Item::Kind::Directive;
      it.directive = std::make_shared<const ast::Directive>(directive(n));
    }
    return it;
  }

  /// Items among n's children from `first`, up to the first non-item.
  std::size_t take_items(const Node& n, std::size_t first, ast::ItemList& out) const {
    std::size_t i = first;
    while (i < n.children.size() && is_item(*n.children[i])) out.push_back(item(*n.children[i++]));
    return i;
  }

  ast::Clause clause(const Node& n, ast::Clause::Kind kind, std::size_t exprs) const {
    ast::Clause c;
    c.kind = kind;
    c.where = where(n);
    for (std::size_t i = 0; i < exprs; ++i) c.exprs.push_back(expr(*n.children.at(i)));
    take_items(n, exprs, c.items);
    return c;
  }

  ast::Directive directive(const Node& n) const {
    using K = ast::Directive::Kind;
    ast::Directive d;
    d.where = where(n);
    d.where.column -= 1;  // point at the '#'
    const auto& ch = n.children;
    auto name = [&](std::size_t i) { return ch.at(i)->string(); };
    if (n.is_type<g::d_declare>() || n.is_type<g::d_local>()) {
      d.kind = n.is_type<g::d_declare>() ? K::Declare : K::Local;
      const std::size_t first = ch.at(0)->is_type<g::string_literal>() ? 1 : 0;  // a deprecation message
      d.name = name(first);
      for (std::size_t i = first + 1; i + 1 < ch.size(); ++i) d.indices.push_back(expr(*ch[i]));
      d.exprs.push_back(expr(*ch.back()));
    } else if (n.is_type<g::d_undef>()) {
      d.kind = K::Undef;
      d.name = name(0);
    } else if (n.is_type<g::d_include>() || n.is_type<g::d_version>() || n.is_type<g::d_debug>() ||
               n.is_type<g::d_warning>() || n.is_type<g::d_error>()) {
      d.kind = n.is_type<g::d_include>()   ? K::Include
               : n.is_type<g::d_version>() ? K::Version
               : n.is_type<g::d_debug>()   ? K::Debug
               : n.is_type<g::d_warning>() ? K::Warning
                                           : K::Error;
      d.exprs.push_back(expr(*ch.at(0)));
    } else if (n.is_type<g::d_if>()) {
      d.kind = K::If;
      ast::Clause first;
      first.kind = ast::Clause::Kind::If;
      first.where = d.where;
      first.exprs.push_back(expr(*ch.at(0)));
      std::size_t i = take_items(n, 1, first.items);
      d.clauses.push_back(std::move(first));
      for (; i < ch.size(); ++i) {
        if (ch[i]->is_type<g::elseif_clause>()) d.clauses.push_back(clause(*ch[i], ast::Clause::Kind::Elseif, 1));
        else d.clauses.push_back(clause(*ch[i], ast::Clause::Kind::Else, 0));
      }
    } else if (n.is_type<g::d_ifdef>() || n.is_type<g::d_ifndef>()) {
      d.kind = n.is_type<g::d_ifdef>() ? K::Ifdef : K::Ifndef;
      d.name = name(0);
      std::size_t i = 1;
      for (; i < ch.size() && !is_item(*ch[i]) && !ch[i]->is_type<g::else_clause>(); ++i) d.indices.push_back(expr(*ch[i]));
      ast::Clause first;
      first.where = d.where;
      i = take_items(n, i, first.items);
      d.clauses.push_back(std::move(first));
      if (i < ch.size()) d.clauses.push_back(clause(*ch[i], ast::Clause::Kind::Else, 0));
    } else if (n.is_type<g::d_switch>()) {
      d.kind = K::Switch;
      d.exprs.push_back(expr(*ch.at(0)));
      for (std::size_t i = 1; i < ch.size(); ++i) {
        if (ch[i]->is_type<g::case_clause>()) d.clauses.push_back(clause(*ch[i], ast::Clause::Kind::Case, 1));
        else if (ch[i]->is_type<g::range_clause>()) d.clauses.push_back(clause(*ch[i], ast::Clause::Kind::Range, 2));
        else d.clauses.push_back(clause(*ch[i], ast::Clause::Kind::Else, 0));
      }
    } else if (n.is_type<g::d_break>()) {
      d.kind = K::Break;
    } else if (n.is_type<g::d_while>()) {
      d.kind = K::While;
      d.exprs.push_back(expr(*ch.at(0)));
      take_items(n, 1, d.items);
    } else if (n.is_type<g::d_for>()) {
      d.kind = K::For;
      d.name = name(0);
      std::size_t i = 1;
      while (i < ch.size() && !is_item(*ch[i])) d.exprs.push_back(expr(*ch[i++]));
      take_items(n, i, d.items);
    } else if (n.is_type<g::d_macro>()) {
      d.kind = K::Macro;
      d.name = name(0);
      std::size_t i = 1;
      for (; i < ch.size() && ch[i]->is_type<g::identifier>(); ++i) d.params.push_back(ch[i]->string());
      const Node& body = *ch.at(i);
      d.body.file = input_.file;
      d.body.begin = input_.byte + static_cast<std::size_t>(body.m_begin.data - input_.text.data());
      d.body.end = input_.byte + static_cast<std::size_t>(body.m_end.data - input_.text.data());
      d.body.line = body.m_begin.line;
      d.body.column = body.m_begin.column;
      d.body_where = where(body);
    } else if (n.is_type<g::d_fopen>()) {
      d.kind = K::Fopen;
      d.name = name(0);
      d.exprs.push_back(expr(*ch.at(1)));
      d.params.push_back(trim_word(ch.at(2)->string()));
    } else if (n.is_type<g::d_fclose>()) {
      d.kind = K::Fclose;
      d.name = name(0);
    } else if (n.is_type<g::d_read>()) {
      d.kind = K::Read;
      d.name = name(0);
      for (std::size_t i = 1; i < ch.size(); ++i) d.params.push_back(ch[i]->string());
    } else if (n.is_type<g::d_write>()) {
      d.kind = K::Write;
      d.name = name(0);
      for (std::size_t i = 1; i < ch.size(); ++i) d.exprs.push_back(expr(*ch[i]));
    } else if (n.is_type<g::d_default>()) {
      d.kind = K::Default;
      take_items(n, 0, d.items);
    }
    return d;
  }

  static std::string unescape(std::string_view quoted) {
    std::string out;
    const std::string_view s = quoted.substr(1, quoted.size() - 2);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] != '\\' || i + 1 >= s.size()) { out += s[i]; continue; }
      const char c = s[++i];
      switch (c) {
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'a': out += '\a'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'v': out += '\v'; break;
        case '0': out += '\0'; break;
        default: out += c; break;  // \\ \" \' and anything else: the character
      }
    }
    return out;
  }

  ast::Expr expr(const Node& n) const {
    using K = ast::Expr::Kind;
    ast::Expr e;
    e.where = where(n);
    const auto& ch = n.children;
    if (n.is_type<g::number>()) {
      e.kind = K::Number;
      e.number = std::strtod(n.string().c_str(), nullptr);
      // 1e400 would become infinity and surface later as a puzzling
      // "radius must be positive"; say what is wrong where it is written.
      if (!std::isfinite(e.number))
        throw ParseFailure{"the number '" + n.string() + "' is too large for a double", where(n)};
    } else if (n.is_type<g::string_literal>()) {
      e.kind = K::String;
      e.text = unescape(n.string_view());
    } else if (n.is_type<g::constant_word>()) {
      e.kind = K::Constant;
      e.text = n.string();
    } else if (n.is_type<g::identifier_use>()) {
      e.text = ch.at(0)->string();
      if (ch.size() > 1) {
        e.kind = K::MacroCall;
        for (const auto& a : ch[1]->children) e.operands.push_back(expr(*a));
      } else {
        e.kind = K::Identifier;
      }
    } else if (n.is_type<g::function_call>()) {
      e.kind = K::Call;
      e.text = ch.at(0)->string();
      for (const auto& a : ch.at(1)->children) e.operands.push_back(expr(*a));
    } else if (n.is_type<g::vector_literal>()) {
      e.kind = K::Vector;
      for (const auto& c : ch) e.operands.push_back(expr(*c));
    } else if (n.is_type<g::color_expression>() || n.is_type<g::color_named_item>()) {
      e.kind = K::Color;
      for (const auto& c : ch) color_part(*c, e);
    } else if (n.is_type<g::unary>()) {
      e.kind = K::Unary;
      e.text = ch.at(0)->string().substr(0, 1);
      e.operands.push_back(expr(*ch.at(1)));
    } else if (n.is_type<g::conditional<false>>() || n.is_type<g::conditional<true>>()) {
      e.kind = K::Ternary;
      for (const auto& c : ch) e.operands.push_back(expr(*c));
    } else if (n.is_type<g::postfix>()) {
      e = expr(*ch.at(0));
      for (std::size_t i = 1; i < ch.size(); ++i) {
        ast::Expr dot;
        dot.where = where(*ch[i]);
        if (ch[i]->is_type<g::index_access>()) {
          dot.kind = K::Index;
          dot.operands.push_back(std::move(e));
          dot.operands.push_back(expr(*ch[i]->children.at(0)));
        } else {
          dot.kind = K::Dot;
          dot.text = ch[i]->string();
          dot.operands.push_back(std::move(e));
        }
        e = std::move(dot);
      }
    } else if (n.is_type<g::array_literal>()) {
      e.kind = K::Array;
      for (const auto& c : ch) {
        if (c->is_type<g::array_initialiser>()) {
          e.has_init = true;
          e.elements.push_back(expr(*c));
        } else {
          e.operands.push_back(expr(*c));
        }
      }
    } else if (n.is_type<g::array_initialiser>()) {
      e.kind = K::ArrayInit;
      for (const auto& c : ch) e.elements.push_back(expr(*c));
    } else if (n.is_type<g::directive_value>()) {
      e.kind = K::Block;
      e.block = std::make_shared<const ast::Item>(item(*ch.at(0)));
    } else if (n.is_type<g::block>() || n.is_type<g::function_block>() || n.is_type<g::layered_texture>()) {
      e.kind = K::Block;
      e.block = std::make_shared<const ast::Item>(item(n));
    } else {
      // A chain of one precedence level: operand (operator operand)*.
      e.kind = K::Binary;
      for (std::size_t i = 0; i < ch.size(); ++i) {
        if (i % 2 == 0) e.operands.push_back(expr(*ch[i]));
        else e.operators.push_back(trim(ch[i]->string()));
      }
    }
    return e;
  }

  void color_part(const Node& n, ast::Expr& e) const {
    if (n.is_type<g::color_keyworded>() || n.is_type<g::color_prefixed>()) {
      for (const auto& c : n.children) color_part(*c, e);
    } else if (n.is_type<g::color_word>()) {
      // `color` itself adds nothing
    } else if (n.is_type<g::color_prefix>()) {
      e.text = n.string();
    } else if (n.is_type<g::color_modifier>()) {
      e.modifier_names.push_back(n.children.at(0)->string());
      e.modifier_values.push_back(expr(*n.children.at(1)));
    } else {
      e.operands.push_back(expr(n));
    }
  }

  static std::string trim_word(const std::string& s) {
    std::size_t n = 0;
    while (n < s.size() && (std::isalnum(static_cast<unsigned char>(s[n])) || s[n] == '_')) ++n;
    return s.substr(0, n);
  }

  /// The operator of an operator node (whose text runs on over whitespace).
  static std::string trim(const std::string& s) {
    if (s.size() >= 2 && s[1] == '=' && (s[0] == '<' || s[0] == '>' || s[0] == '!')) return s.substr(0, 2);
    return s.substr(0, 1);
  }

  const ParseInput& input_;
  const ParseContext& context_;
};

}  // namespace

namespace grammar {

std::string describe_token(const char* p, const char* end) {
  if (p >= end) return "end of file";
  const auto is_word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  const char* q = p;
  if (*q == '#') {
    ++q;
    while (q < end && (*q == ' ' || *q == '\t')) ++q;
    const char* w = q;
    while (q < end && is_word(*q)) ++q;
    if (q > w) return "'#" + std::string(w, q) + "'";
    return "'#'";
  }
  if (is_word(*q) || *q == '.') {
    while (q < end && (is_word(*q) || *q == '.') && q - p < 40) ++q;
    return "'" + std::string(p, q) + "'";
  }
  if (*q == '"') {
    ++q;
    while (q < end && *q != '"' && *q != '\n' && q - p < 40) ++q;
    if (q < end && *q == '"') ++q;
    return "'" + std::string(p, q) + "'";
  }
  const unsigned char c = static_cast<unsigned char>(*q);
  if (c < 32 || c >= 127) {
    static const char* hex = "0123456789abcdef";
    return std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
  }
  return "'" + std::string(1, *q) + "'";
}

}  // namespace grammar

std::shared_ptr<const ast::ItemList> parse_items(const ParseInput& input, const KeywordTable& keywords,
                                                 int max_depth) {
  ParseContext ctx;
  ctx.keywords = &keywords;
  ctx.max_depth = max_depth;
  ctx.text = input.text;
  const tao::pegtl::internal::iterator start(input.text.data(), input.byte, input.line, input.column);
  tao::pegtl::memory_input<> in(start, input.text.data() + input.text.size(), input.name);
  try {
    auto root = pt::parse<grammar::file, selector, tao::pegtl::nothing, grammar::control>(in, ctx);
    if (!root) throw ParseFailure{"syntax error", {input.name, 1, 1}};
    splice(*root);
    return std::make_shared<const ast::ItemList>(Converter(input, ctx).items(*root));
  } catch (const grammar::DeferredConditional& d) {
    // A conditional opens or closes a block: the items before the one that
    // holds it parse as usual; the rest waits for evaluation, which chooses
    // the branch (token_conditionals.hpp).
    ParseInput prefix = input;
    prefix.text = input.text.substr(0, ctx.item_begin);
    auto items = std::make_shared<ast::ItemList>(*parse_items(prefix, keywords, max_depth));
    auto rest = std::make_shared<ast::DeferredText>();
    rest->text = std::string(input.text.substr(ctx.item_begin));
    rest->name = input.name;
    rest->file = input.file;
    rest->byte = input.byte + ctx.item_begin;
    rest->line = ctx.item_line;
    rest->column = ctx.item_column;
    rest->trigger = d.offset - ctx.item_begin;
    ast::Item item;
    item.kind = ast::Item::Kind::Deferred;
    item.where = {input.name, static_cast<int>(ctx.item_line), static_cast<int>(ctx.item_column)};
    item.deferred = std::move(rest);
    items->push_back(std::move(item));
    return items;
  } catch (const tao::pegtl::parse_error& e) {
    const auto& p = e.positions().front();
    throw ParseFailure{std::string(e.message()),
                       {input.name, static_cast<int>(p.line), static_cast<int>(p.column)}};
  }
}

std::size_t analyze_grammar() { return tao::pegtl::analyze<grammar::file>(1); }

}  // namespace vermeer::lang
