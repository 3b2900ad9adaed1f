#include "core/Parser.hpp"

#include "core/Error.hpp"
#include "core/Lexer.hpp"
#include "core/Spelling.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <system_error>

namespace gcsph::core {

namespace {

bool integerSyntax(const Token& t) { return t.kind == Token::Kind::number && unsignedIntegerText(t.text); }

std::string describeToken(const Token& t)
{
  switch (t.kind) {
  case Token::Kind::word: return "word '" + t.text + "'";
  case Token::Kind::string: return "string \"" + t.text + "\"";
  case Token::Kind::number: return "number " + t.text;
  case Token::Kind::macro: return "macro '$" + t.text + "'";
  case Token::Kind::directive: return "directive '#" + t.text + "'";
  case Token::Kind::punctuation: return "'" + t.text + "'";
  case Token::Kind::end: return "end of file";
  }
  return {};
}

std::string position(const Token& t) { return "line " + std::to_string(t.line) + ", column " + std::to_string(t.column); }

// The whole file; a directory or a missing file is reported by the caller.
std::optional<std::string> readText(const std::filesystem::path& file)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return std::move(s).str();
}

}  // namespace

Parser::Parser(std::string fileName) : file_(std::make_shared<const std::string>(std::move(fileName))) {}

void Parser::fail(const Source& src, const Token& at, const std::string& message, const std::string& keyword) const
{
  throw FatalIOError(SourceLocation{src.name, at.line, at.column}, message, keyword);
}

Dictionary Parser::parseFile(const std::filesystem::path& file)
{
  const std::optional<std::string> text = readText(file);
  if (!text) throw FatalIOError(SourceLocation{file.string()}, "cannot open the dictionary file");
  Parser parser(file.string());
  Source src;
  src.name = file.string();
  src.dir = file.parent_path();
  src.text = *text;
  std::error_code ec;
  parser.includeNames_.push_back(src.name);
  parser.includePaths_.push_back(std::filesystem::weakly_canonical(file, ec));
  return parser.parseTop(src);
}

Dictionary Parser::parseText(std::string_view text, const std::string& fileName,
                             const std::optional<std::filesystem::path>& includeDir)
{
  Parser parser(fileName);
  Source src;
  src.name = fileName;
  src.canInclude = includeDir.has_value();
  if (includeDir) src.dir = *includeDir;
  src.text = std::string(text);
  parser.includeNames_.push_back(src.name);
  parser.includePaths_.emplace_back();  // not a file: cannot be part of a cycle
  return parser.parseTop(src);
}

Dictionary Parser::parseTop(Source& src)
{
  src.sharedName = file_;
  src.tokens = Lexer(src.text, src.name).tokenize();
  if (src.tokens.size() == 1) throw FatalIOError(SourceLocation{src.name}, "empty dictionary: the file has no entries");
  Dictionary root;
  root.file_ = file_;
  root.where_ = SourceLocation{src.name};
  root.bodyEnd_ = DictionarySourceRange{src.name, src.text.size(), src.text.size()};
  scopes_.push_back(&root);
  parseEntries(src, root, nullptr, 0);
  scopes_.pop_back();
  return root;
}

DictionaryItem Parser::item(const Source& src, const Token& t) const
{
  DictionaryItem i;
  switch (t.kind) {
  case Token::Kind::word: i.kind = DictionaryItem::Kind::word; break;
  case Token::Kind::string: i.kind = DictionaryItem::Kind::string; break;
  case Token::Kind::number: i.kind = DictionaryItem::Kind::number; break;
  default: i.kind = DictionaryItem::Kind::list; break;
  }
  i.text = t.text;
  i.number = t.number;
  i.file = src.sharedName;
  i.line = t.line;
  i.column = t.column;
  return i;
}

void Parser::charge(const Source& src, std::size_t values, const Token& at)
{
  values_ += values;
  if (values_ > maxValues) {
    fail(src, at, "the dictionary is too large: more than " + std::to_string(maxValues) +
                      " values after expanding macros and uniform lists");
  }
}

void Parser::checkDuplicate(const Source& src, const Dictionary& dict, const Token& keyword) const
{
  const DictionaryEntry* e = dict.findLocal(keyword.text);
  if (e && !e->inherited) {
    fail(src, keyword, "duplicate entry (first defined at " + e->where.str() + ")", dict.fullKey(keyword.text));
  }
}

void Parser::parseEntries(Source& src, Dictionary& dict, const Token* open, int depth)
{
  while (true) {
    const Token& t = src.tokens[src.pos];
    switch (t.kind) {
    case Token::Kind::end:
      if (open) {
        fail(src, *open, "unexpected end of file: the '{' of " +
                             (dict.scope().empty() ? std::string("this dictionary") : "'" + dict.scope() + "'") +
                             " has no matching '}'");
      }
      return;
    case Token::Kind::punctuation:
      if (t.isPunctuation('}') && open) {
        dict.bodyEnd_ = DictionarySourceRange{src.name, t.begin, t.begin};
        ++src.pos;
        return;
      }
      if (t.isPunctuation('}')) fail(src, t, "unexpected '}' without a matching '{'");
      fail(src, t, "expected a keyword, found " + describeToken(t));
    case Token::Kind::directive:
      ++src.pos;
      if (t.text != "include") fail(src, t, "unknown directive '#" + t.text + "' (only #include is supported)");
      include(src, dict, t, depth);
      break;
    case Token::Kind::macro:
      ++src.pos;
      mergeMacro(src, dict, t);
      break;
    case Token::Kind::word:
      ++src.pos;
      parseEntry(src, dict, t, depth);
      break;
    default: fail(src, t, "expected a keyword, found " + describeToken(t));
    }
  }
}

void Parser::parseEntry(Source& src, Dictionary& dict, const Token& keyword, int depth)
{
  const std::string key = dict.fullKey(keyword.text);
  if (keyword.text.find('/') != std::string::npos) {
    fail(src, keyword, "a keyword must not contain '/' (it separates the scopes of a lookup)", key);
  }
  checkDuplicate(src, dict, keyword);

  DictionaryEntry entry;
  entry.keyword = keyword.text;
  entry.where = SourceLocation{src.name, keyword.line, keyword.column};
  const Token& next = src.tokens[src.pos];
  defining_.emplace_back(&dict, keyword.text);
  if (next.isPunctuation('{')) {
    if (depth + 1 > maxDepth) fail(src, next, "dictionaries and lists nested deeper than " + std::to_string(maxDepth) + " levels");
    ++src.pos;
    entry.dict = dict.makeChild(keyword.text, entry.where);
    // Insert before parsing the body so that a macro inside it naming this entry is
    // recognised as recursive; the pointer to the child stays valid.
    Dictionary* child = entry.dict.get();
    const DictionaryEntry* existing = dict.findLocal(keyword.text);
    if (existing) {
      dict.replace(dict.index_.at(keyword.text), std::move(entry));
    } else {
      dict.insert(std::move(entry));
    }
    scopes_.push_back(child);
    parseEntries(src, *child, &next, depth + 1);
    scopes_.pop_back();
    const Token& close = src.tokens[src.pos - 1];
    dict.findLocal(keyword.text)->range = DictionarySourceRange{src.name, next.begin, close.end};
  } else {
    parseValue(src, dict, entry, keyword, depth);
    charge(src, 1, keyword);
    const DictionaryEntry* existing = dict.findLocal(keyword.text);
    if (existing) {
      dict.replace(dict.index_.at(keyword.text), std::move(entry));
    } else {
      dict.insert(std::move(entry));
    }
  }
  defining_.pop_back();
}

void Parser::parseValue(Source& src, Dictionary& dict, DictionaryEntry& entry, const Token& keyword, int depth)
{
  const std::string key = dict.fullKey(keyword.text);
  const Token* first = nullptr;
  const Token* last = &keyword;
  while (true) {
    const Token& t = src.tokens[src.pos];
    if (t.isPunctuation(';')) {
      if (!first) fail(src, t, "missing value before ';'", key);
      entry.range = DictionarySourceRange{src.name, first->begin, last->end};
      ++src.pos;
      return;
    }
    if (t.kind == Token::Kind::end || t.isPunctuation('}')) {
      if (!first) fail(src, t, "missing value and ';' (found " + describeToken(t) + ")", key);
      fail(src, *last, "missing ';' at the end of the value (found " + describeToken(t) + ")", key);
    }
    if (entry.dict) {
      fail(src, t, "a macro naming a dictionary must be the whole value (found " + describeToken(t) + " after it)", key);
    }
    // A value rarely continues on a new line with a word or number; a forgotten ';'
    // does (OpenFOAM would silently read `a 1 <newline> b 2;` as a = "1 b 2").
    if (first && t.line > last->line &&
        (t.kind == Token::Kind::word || t.kind == Token::Kind::number || t.kind == Token::Kind::string ||
         t.kind == Token::Kind::macro)) {
      fail(src, *last,
           "missing ';' at the end of the value (line " + std::to_string(t.line) + " goes on with " +
               describeToken(t) + ")",
           key);
    }
    if (t.isPunctuation('{')) {
      fail(src, t, "unexpected '{' in a value (the '{' of a sub-dictionary must follow its keyword)", key);
    }
    if (t.isPunctuation(')')) fail(src, t, "unexpected ')' without a matching '('", key);
    if (t.kind == Token::Kind::directive) {
      fail(src, t, "directive '#" + t.text + "' is only allowed between entries", key);
    }
    if (!first) first = &t;
    if (t.kind == Token::Kind::macro) {
      ++src.pos;
      const DictionaryEntry& m = resolveMacro(src, t);
      if (m.isDict()) {
        if (!entry.value.empty() || !src.tokens[src.pos].isPunctuation(';')) {
          fail(src, t,
               "macro '$" + t.text + "' names a dictionary: use it as the whole value ('key $" + t.text +
                   ";') or alone to merge its entries",
               key);
        }
        charge(src, countValues(*m.dict), t);
        entry.dict = std::make_unique<Dictionary>(*m.dict);
        entry.dict->rebase(key, dict.file_, dict.log_);
        entry.dict->where_ = entry.where;
      } else {
        charge(src, countValues(m.value), t);
        entry.value.insert(entry.value.end(), m.value.begin(), m.value.end());
      }
      last = &t;
      continue;
    }
    if (!parseElement(src, entry.value, depth)) fail(src, t, "unexpected " + describeToken(t), key);
    last = &src.tokens[src.pos - 1];
  }
}

// One element of a value or list: a word, string, number, ( list ), N( list ) or N{v}.
bool Parser::parseElement(Source& src, std::vector<DictionaryItem>& out, int depth)
{
  const Token& t = src.tokens[src.pos];
  if (t.isPunctuation('(')) {
    ++src.pos;
    out.push_back(parseList(src, t, depth + 1));
    return true;
  }
  if (t.kind == Token::Kind::number && integerSyntax(t)) {
    const Token& next = src.tokens[src.pos + 1];
    if (next.isPunctuation('(')) {
      src.pos += 2;
      DictionaryItem list = parseList(src, next, depth + 1);
      std::uint64_t n = 0;
      const auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), n);
      if (ec != std::errc() || n != list.list.size()) {
        fail(src, t, "the list's length " + t.text + " does not match its " + std::to_string(list.list.size()) +
                         (list.list.size() == 1 ? " element" : " elements"));
      }
      out.push_back(std::move(list));
      return true;
    }
    if (next.isPunctuation('{')) {
      src.pos += 2;
      out.push_back(parseUniformList(src, t, depth + 1));
      return true;
    }
  }
  if (t.kind == Token::Kind::word || t.kind == Token::Kind::string || t.kind == Token::Kind::number) {
    ++src.pos;
    out.push_back(item(src, t));
    return true;
  }
  return false;
}

DictionaryItem Parser::parseList(Source& src, const Token& open, int depth)
{
  if (depth > maxDepth) fail(src, open, "dictionaries and lists nested deeper than " + std::to_string(maxDepth) + " levels");
  DictionaryItem list = item(src, open);
  list.kind = DictionaryItem::Kind::list;
  list.text.clear();
  while (true) {
    const Token& t = src.tokens[src.pos];
    if (t.isPunctuation(')')) {
      ++src.pos;
      return list;
    }
    if (t.kind == Token::Kind::end) fail(src, open, "unterminated list: '(' has no matching ')'");
    if (t.kind == Token::Kind::macro) {
      ++src.pos;
      const DictionaryEntry& m = resolveMacro(src, t);
      if (m.isDict()) fail(src, t, "macro '$" + t.text + "' names a dictionary, which cannot be a list element");
      charge(src, countValues(m.value), t);
      list.list.insert(list.list.end(), m.value.begin(), m.value.end());
      continue;
    }
    if (!parseElement(src, list.list, depth)) {
      fail(src, t, "expected a list element or the ')' closing the list opened at " + position(open) + ", found " +
                       describeToken(t));
    }
  }
}

DictionaryItem Parser::parseUniformList(Source& src, const Token& count, int depth)
{
  const Token& open = src.tokens[src.pos - 1];
  std::uint64_t n = 0;
  const auto [ptr, ec] = std::from_chars(count.text.data(), count.text.data() + count.text.size(), n);
  std::vector<DictionaryItem> value;
  const Token& t = src.tokens[src.pos];
  if (!parseElement(src, value, depth)) {
    fail(src, t, "expected the value of the uniform list " + count.text + "{...}, found " + describeToken(t));
  }
  if (!src.tokens[src.pos].isPunctuation('}')) {
    fail(src, src.tokens[src.pos], "expected the '}' closing the uniform list opened at " + position(open) +
                                       ", found " + describeToken(src.tokens[src.pos]));
  }
  ++src.pos;
  const std::size_t each = countValues(value);
  if (ec != std::errc() || n > maxValues || n * each > maxValues) {
    fail(src, count, "the uniform list " + count.text + "{...} is too large (at most " + std::to_string(maxValues) +
                         " values)");
  }
  charge(src, n * each, count);
  DictionaryItem list = item(src, count);
  list.kind = DictionaryItem::Kind::list;
  list.text.clear();
  list.list.assign(n, value.front());
  return list;
}

const DictionaryEntry& Parser::resolveMacro(const Source& src, const Token& macro) const
{
  const std::string& name = macro.text;
  std::size_t scope = scopes_.size() - 1;
  std::size_t start = 0;
  bool explicitScope = false;
  if (name[0] == '/') {  // $/a: from the top level
    scope = 0;
    start = 1;
    explicitScope = true;
  }
  while (name.compare(start, 3, "../") == 0) {
    if (scope == 0) fail(src, macro, "macro '$" + name + "' goes above the top-level dictionary");
    --scope;
    start += 3;
    explicitScope = true;
  }
  std::vector<std::string> components;
  for (std::size_t i = start;;) {
    const std::size_t slash = name.find('/', i);
    components.push_back(name.substr(i, slash == std::string::npos ? std::string::npos : slash - i));
    if (slash == std::string::npos) break;
    i = slash + 1;
  }
  for (const auto& c : components) {
    if (c.empty() || c == "..") fail(src, macro, "malformed macro name '$" + name + "'");
  }
  auto beingDefined = [this](const Dictionary* d, const std::string& k) {
    return std::find(defining_.begin(), defining_.end(), std::make_pair(d, k)) != defining_.end();
  };
  auto recursive = [&]() {
    fail(src, macro, "recursive macro '$" + name + "': it refers to the entry being defined");
  };

  const DictionaryEntry* e = nullptr;
  for (std::size_t i = scope + 1; i-- > 0;) {
    if (beingDefined(scopes_[i], components[0])) recursive();
    e = scopes_[i]->findLocal(components[0]);
    if (e || explicitScope) break;
  }
  auto unknown = [&](const Dictionary& where, const std::string& missing) {
    std::string message = "unknown macro '$" + name + "': no entry '" + missing + "' in " +
                          (where.scope().empty() ? std::string("the top-level dictionary") : "'" + where.scope() + "'");
    std::vector<std::string> candidates = where.keys();
    const std::string hint = closestMatch(missing, candidates);
    if (!hint.empty()) message += "; did you mean '" + hint + "'?";
    fail(src, macro, message);
  };
  if (!e) unknown(*scopes_[scope], components[0]);
  for (std::size_t k = 1; k < components.size(); ++k) {
    if (!e->isDict()) {
      fail(src, macro, "macro '$" + name + "': '" + components[k - 1] + "' is " + e->describe() + ", not a dictionary");
    }
    if (beingDefined(e->dict.get(), components[k])) recursive();
    const DictionaryEntry* next = e->dict->findLocal(components[k]);
    if (!next) unknown(*e->dict, components[k]);
    e = next;
  }
  return *e;
}

void Parser::mergeMacro(Source& src, Dictionary& dict, const Token& macro)
{
  const DictionaryEntry& m = resolveMacro(src, macro);
  if (!m.isDict()) {
    fail(src, macro, "macro '$" + macro.text + "' at the start of an entry must name a dictionary to merge, but '" +
                         macro.text + "' is " + m.describe());
  }
  charge(src, countValues(*m.dict), macro);
  const Dictionary copy = *m.dict;  // m may live in `dict`, which the merge changes
  for (const DictionaryEntry& e : copy.entries()) {
    DictionaryEntry merged = e;
    merged.inherited = true;
    merged.range = {};
    if (merged.dict) merged.dict->rebase(dict.fullKey(e.keyword), dict.file_, dict.log_);
    const auto it = dict.index_.find(e.keyword);
    if (it == dict.index_.end()) {
      dict.insert(std::move(merged));
    } else {
      dict.replace(it->second, std::move(merged));
    }
  }
  if (src.tokens[src.pos].isPunctuation(';')) ++src.pos;
}

void Parser::include(Source& src, Dictionary& dict, const Token& directive, int depth)
{
  const Token& file = src.tokens[src.pos];
  if (file.kind != Token::Kind::string) {
    fail(src, directive, "#include must be followed by a quoted file name, found " + describeToken(file));
  }
  ++src.pos;
  if (!src.canInclude) {
    fail(src, directive, "#include \"" + file.text + "\" cannot be resolved: this dictionary was not read from a file");
  }
  if (file.text.empty()) fail(src, file, "#include of an empty file name");
  const std::filesystem::path path = src.dir / file.text;
  Source inc;
  inc.name = (std::filesystem::path(src.name).parent_path() / file.text).lexically_normal().string();
  if (src.name.front() == '<') inc.name = path.lexically_normal().string();
  inc.sharedName = std::make_shared<const std::string>(inc.name);
  inc.dir = path.parent_path();

  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
  const auto cycle = std::find(includePaths_.begin(), includePaths_.end(), canonical);
  if (!canonical.empty() && cycle != includePaths_.end()) {
    std::string chain;
    for (auto i = static_cast<std::size_t>(cycle - includePaths_.begin()); i < includeNames_.size(); ++i) {
      chain += includeNames_[i] + " -> ";
    }
    fail(src, directive, "#include cycle: " + chain + inc.name);
  }
  if (includeNames_.size() >= static_cast<std::size_t>(maxDepth)) {
    fail(src, directive, "#include nested deeper than " + std::to_string(maxDepth) + " files");
  }
  const std::optional<std::string> text = readText(path);
  if (!text) fail(src, directive, "cannot open the included file '" + file.text + "'");
  inc.text = *text;
  inc.tokens = Lexer(inc.text, inc.name).tokenize();
  includeNames_.push_back(inc.name);
  includePaths_.push_back(canonical);
  parseEntries(inc, dict, nullptr, depth);
  includeNames_.pop_back();
  includePaths_.pop_back();
}

}  // namespace gcsph::core
