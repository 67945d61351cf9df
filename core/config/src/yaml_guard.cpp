#include "yaml_guard.hpp"

#include <algorithm>
#include <cstring>
#include <istream>
#include <streambuf>
#include <unordered_map>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "opspace/math/error.hpp"
#include "yaml_tree.hpp"

namespace opspace::yaml_guard {

namespace {

std::string lineText(const YAML::Mark& m) {
  return m.line >= 0 ? ":" + std::to_string(m.line + 1) : std::string();
}

/// A key or path for messages: at most 200 characters.
std::string shortened(const std::string& s) {
  return s.size() <= 200 ? s : s.substr(0, 197) + "...";
}

std::size_t utf8Chars(const char* b, const char* e) {
  std::size_t n = 0;
  for (; b < e; ++b) n += (static_cast<unsigned char>(*b) & 0xC0) != 0x80;
  return n;
}

std::string nestingMessage() {
  return "nesting deeper than " + std::to_string(kMaxNesting) + " levels: expected at most " +
         std::to_string(kMaxNesting) + " maps and sequences inside one another, got more";
}

std::string keyLengthMessage(std::size_t chars) {
  return "expected a key of at most " + std::to_string(kMaxKeyChars) + " characters, got one of " +
         std::to_string(chars);
}

bool separates(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' ||
         (c != '\0' && std::strchr(kIndicators, c));
}

/// Tokens of [b, e): each indicator character and each word start. An upper bound of what
/// yaml-cpp's scanner makes of the text (each of its tokens starts at one of them, a few at the
/// same one), whatever the context (quotes, comments), so it cannot be fooled.
std::size_t countTokens(const char* b, const char* e, bool after_separator) {
  std::size_t n = 0;
  for (; b < e; ++b) {
    const char c = *b;
    const bool sep = separates(c);
    if (c != '\0' && std::strchr(kIndicators, c))
      ++n;
    else if (!sep && after_separator)
      ++n;
    after_separator = sep;
  }
  return n;
}

/// Hands the text to the parser in chunks, and ends it early (exceeded()) when more than
/// kMaxPendingTokens lie between the last event the parser made and the end of what it was given.
class BudgetBuffer final : public std::streambuf {
 public:
  explicit BudgetBuffer(const std::string& text) : text_(text) {
    std::size_t total = 0;
    for (std::size_t at = 0; at < text_.size(); at += kChunk) {
      prefix_.push_back(total);
      total += tokens(at, std::min(at + kChunk, text_.size()));
    }
    prefix_.push_back(total);
  }
  /// The parser made an event at byte `pos` (UTF-8: the mark's pos is a byte offset).
  void seen(std::size_t pos) { seen_ = std::max(seen_, std::min(pos, text_.size())); }
  bool exceeded() const { return exceeded_; }
  std::size_t seenPos() const { return seen_; }

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    if (handed_ >= text_.size()) return traits_type::eof();
    if (tokensBefore(handed_) - tokensBefore(std::min(seen_, handed_)) > kMaxPendingTokens) {
      exceeded_ = true;
      return traits_type::eof();
    }
    char* base = const_cast<char*>(text_.data());
    const std::size_t next = std::min(handed_ + kChunk, text_.size());
    setg(base + handed_, base + handed_, base + next);
    handed_ = next;
    return traits_type::to_int_type(*gptr());
  }

 private:
  static constexpr std::size_t kChunk = 4096;
  std::size_t tokens(std::size_t from, std::size_t to) const {
    return countTokens(text_.data() + from, text_.data() + to,
                       from == 0 || separates(text_[from - 1]));
  }
  std::size_t tokensBefore(std::size_t pos) const {
    const std::size_t k = pos / kChunk;
    return prefix_[k] + tokens(k * kChunk, pos);
  }

  const std::string& text_;
  std::vector<std::size_t> prefix_;  ///< Tokens before each chunk.
  std::size_t handed_ = 0, seen_ = 0;
  bool exceeded_ = false;
};

/// The checks of each parser event, made before the event is handed on to the tree builder.
class StructureGuard final : public YAML::EventHandler {
 public:
  StructureGuard(std::string file, BudgetBuffer& buffer, TreeBuilder& tree)
      : file_(std::move(file)), buffer_(buffer), tree_(tree) {}
  void OnDocumentStart(const YAML::Mark& m) override {
    buffer_.seen(m.pos);
    tree_.OnDocumentStart(m);
  }
  void OnDocumentEnd() override { tree_.OnDocumentEnd(); }
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override {
    node(m, nullptr);
    leaf(m, a);
    tree_.OnNull(m, a);
  }
  void OnScalar(const YAML::Mark& m, const std::string& tag, YAML::anchor_t a,
                const std::string& value) override {
    node(m, &value);
    leaf(m, a);
    tree_.OnScalar(m, tag, a, value);
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t a) override {
    node(m, nullptr);
    for (const Frame& f : open_)
      if (f.anchor == a && a != YAML::NullAnchor)
        fail(m, "",
             "expected an alias to a node defined before it, got an alias (*) inside the "
             "node it refers to (a cycle)");
    const std::size_t n = a < sizes_.size() ? sizes_[a] : 1;
    aliased_ = aliased_ || n > 1;
    add(m, n);
    tree_.OnAlias(m, a);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t a,
                       YAML::EmitterStyle::value style) override {
    start(m, a, false);
    tree_.OnSequenceStart(m, tag, a, style);
  }
  void OnSequenceEnd() override {
    end();
    tree_.OnSequenceEnd();
  }
  void OnMapStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t a,
                  YAML::EmitterStyle::value style) override {
    start(m, a, true);
    tree_.OnMapStart(m, tag, a, style);
  }
  void OnMapEnd() override {
    end();
    tree_.OnMapEnd();
  }

 private:
  struct Frame {
    YAML::anchor_t anchor = YAML::NullAnchor;
    std::size_t count = 0;  ///< Nodes inside this collection, aliases expanded.
    int line = 0;           ///< Where it starts (1-based).
    bool is_map = false;
    bool want_key = true;                        ///< A map: the next node is a key.
    std::size_t entries = 0;                     ///< Keys of a map, elements of a sequence.
    std::string key;                             ///< A map: the key of the entry being read.
    std::unordered_map<std::string, int> lines;  ///< A map: the line of each key.
  };

  /// The key path of the node being read below the first `depth` open collections.
  std::string path(std::size_t depth) const {
    std::string p;
    for (std::size_t i = 0; i < depth && i < open_.size(); ++i) {
      const Frame& f = open_[i];
      if (f.is_map)
        p += (p.empty() ? "" : ".") + f.key;
      else
        p += "[" + std::to_string(f.entries - 1) + "]";
    }
    return shortened(p);
  }
  [[noreturn]] void fail(const YAML::Mark& m, const std::string& key_path,
                         const std::string& message) const {
    failAt(m.line + 1, key_path, message);
  }
  [[noreturn]] void failAt(int line, const std::string& key_path,
                           const std::string& message) const {
    throw ConfigError(file_ + ":" + std::to_string(line) + ": " +
                      (key_path.empty() ? "" : "key '" + key_path + "': ") + message);
  }

  /// Every node: its place in the collection it is in (a key, a value or an element).
  void node(const YAML::Mark& m, const std::string* scalar) {
    buffer_.seen(m.pos);
    if (open_.empty()) return;
    Frame& p = open_.back();
    if (p.is_map && !p.want_key) {
      p.want_key = true;
      return;
    }
    if (++p.entries > kMaxEntries)
      failAt(p.line, path(open_.size() - 1),
             std::string("expected a ") + (p.is_map ? "map" : "sequence") + " of at most " +
                 std::to_string(kMaxEntries) + (p.is_map ? " keys" : " elements") + ", got more");
    if (!p.is_map) return;
    p.want_key = false;
    p.key = scalar ? *scalar : "?";
    if (!scalar) return;
    const std::size_t chars = utf8Chars(scalar->data(), scalar->data() + scalar->size());
    if (chars > kMaxKeyChars) fail(m, path(open_.size()), keyLengthMessage(chars));
    const auto [it, inserted] = p.lines.emplace(*scalar, m.line + 1);
    if (!inserted)
      fail(m, path(open_.size()),
           "duplicate key: expected each key once in a map, got it again (first at line " +
               std::to_string(it->second) + ")");
  }
  void add(const YAML::Mark& m, std::size_t n) {
    total_ += n;
    if (total_ > kMaxNodes)
      fail(m, "",
           "expected at most " + std::to_string(kMaxNodes) +
               (aliased_ ? " nodes with aliases expanded, got more (an alias bomb?)"
                         : " nodes, got more"));
    if (!open_.empty()) open_.back().count += n;
  }
  void setSize(YAML::anchor_t a, std::size_t n) {
    if (a == YAML::NullAnchor) return;
    if (sizes_.size() <= a) sizes_.resize(a + 1, 1);
    sizes_[a] = n;
  }
  void leaf(const YAML::Mark& m, YAML::anchor_t a) {
    setSize(a, 1);
    add(m, 1);
  }
  void start(const YAML::Mark& m, YAML::anchor_t a, bool is_map) {
    node(m, nullptr);
    add(m, 1);  // the collection itself, counted in its parent
    if (open_.size() >= static_cast<std::size_t>(kMaxNesting))
      fail(m, path(open_.size()), nestingMessage());
    Frame f;
    f.anchor = a;
    f.line = m.line + 1;
    f.is_map = is_map;
    open_.push_back(std::move(f));
  }
  void end() {
    if (open_.empty()) return;
    const std::size_t count = open_.back().count;
    setSize(open_.back().anchor, count + 1);
    open_.pop_back();
    if (!open_.empty()) open_.back().count += count;  // its contents (total_ has them)
  }

  std::string file_;
  BudgetBuffer& buffer_;
  TreeBuilder& tree_;
  std::vector<Frame> open_;
  std::vector<std::size_t> sizes_;
  std::size_t total_ = 0;
  bool aliased_ = false;
};

/// The characters of the longest key before a ':' on the line of `pos` (a key is what lies
/// between the line's start, '{', '[', ',', '-' or '?' and a ':' ending a key).
std::size_t longestKeyOnLine(const std::string& text, std::size_t pos) {
  pos = std::min(pos, text.size());
  const std::size_t begin = pos == 0 ? 0 : text.rfind('\n', pos - 1) + 1;  // npos + 1 = 0
  const std::size_t end = std::min(text.find('\n', pos), text.size());
  std::size_t from = begin, longest = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const char c = text[i];
    if (c == '{' || c == '[' || c == ',') from = i + 1;
    if (c != ':' || !(i + 1 == end || std::strchr(" \t\r{}[],", text[i + 1]))) continue;
    std::size_t b = from, e = i;
    while (b < e && std::strchr(" \t-?\"'", text[b])) ++b;
    while (e > b && std::strchr(" \t\"'", text[e - 1])) --e;
    longest = std::max(longest, utf8Chars(text.data() + b, text.data() + e));
    from = i + 1;
  }
  return longest;
}

}  // namespace

std::string syntaxMessage(const YAML::Exception& e, const std::string& text,
                          const std::string& file) {
  const std::string where = file + lineText(e.mark);
  if (dynamic_cast<const YAML::DeepRecursion*>(&e)) return where + ": " + nestingMessage();
  if (e.mark.pos >= 0) {
    const std::size_t key = longestKeyOnLine(text, static_cast<std::size_t>(e.mark.pos));
    if (key > kMaxKeyChars) return where + ": " + keyLengthMessage(key);
  }
  return where + ": YAML syntax error: " + e.msg;
}

YAML::Node parse(const std::string& text, const std::string& file) {
  BudgetBuffer buffer(text);
  std::istream in(&buffer);
  auto held = [&] {
    const std::size_t at = buffer.seenPos();
    const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
    return ConfigError(file + ":" + std::to_string(line) + ": expected at most " +
                       std::to_string(kMaxPendingTokens) +
                       " YAML tokens (words and indicators) in one flow collection or line, got "
                       "more");
  };
  TreeBuilder tree;
  try {
    YAML::Parser parser(in);
    StructureGuard guard(file, buffer, tree);
    parser.HandleNextDocument(guard);
  } catch (const YAML::Exception& e) {
    if (buffer.exceeded()) throw held();
    throw ConfigError(syntaxMessage(e, text, file));
  } catch (const ConfigError&) {
    if (buffer.exceeded()) throw held();  // found in what the parser saw of a cut text
    throw;
  }
  if (buffer.exceeded()) throw held();
  return tree.root();
}

}  // namespace opspace::yaml_guard
