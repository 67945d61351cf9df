#include "opspace/sweep/json_line.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace opspace::sweep {

const Json* Json::find(const std::string& key) const {
  for (const auto& f : fields)
    if (f.first == key) return &f.second;
  return nullptr;
}

std::string Json::str(const std::string& key) const {
  const Json* j = find(key);
  return j ? j->text : "";
}

namespace {

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  Json document() {
    Json j = value();
    skip();
    if (i_ != s_.size()) bad("trailing characters");
    return j;
  }

 private:
  [[noreturn]] void bad(const char* what) const {
    throw std::runtime_error(std::string("bad JSON (") + what + ") at column " +
                             std::to_string(i_ + 1));
  }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\r' || s_[i_] == '\n'))
      ++i_;
  }
  char peek() {
    skip();
    if (i_ >= s_.size()) bad("unexpected end");
    return s_[i_];
  }
  void expect(char c) {
    if (peek() != c) bad("unexpected character");
    ++i_;
  }
  void word(const char* w, Json::Kind kind, Json& j) {
    const std::string ws(w);
    if (s_.compare(i_, ws.size(), ws) != 0) bad("unknown word");
    i_ += ws.size();
    j.kind = kind;
    j.text = kind == Json::Kind::kNull ? "" : ws;
  }
  Json value() {
    Json j;
    const char c = peek();
    if (c == '{') return object();
    if (c == '[') return array();
    if (c == '"') {
      j.kind = Json::Kind::kString;
      j.text = string();
    } else if (c == 't') {
      word("true", Json::Kind::kBool, j);
    } else if (c == 'f') {
      word("false", Json::Kind::kBool, j);
    } else if (c == 'n') {
      word("null", Json::Kind::kNull, j);
    } else {
      const std::size_t b = i_;
      while (i_ < s_.size() && std::string("+-0123456789.eE").find(s_[i_]) != std::string::npos)
        ++i_;
      if (i_ == b) bad("expected a value");
      j.kind = Json::Kind::kNumber;
      j.text = s_.substr(b, i_ - b);
    }
    return j;
  }
  Json array() {
    Json j;
    j.kind = Json::Kind::kArray;
    expect('[');
    if (peek() == ']') return ++i_, j;
    for (;;) {
      j.items.push_back(value());
      if (peek() == ']') return ++i_, j;
      expect(',');
    }
  }
  Json object() {
    Json j;
    j.kind = Json::Kind::kObject;
    expect('{');
    if (peek() == '}') return ++i_, j;
    for (;;) {
      if (peek() != '"') bad("expected a key");
      std::string k = string();
      expect(':');
      j.fields.emplace_back(std::move(k), value());
      if (peek() == '}') return ++i_, j;
      expect(',');
    }
  }
  static void utf8(unsigned cp, std::string& out) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  std::string string() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= s_.size()) bad("unexpected end");
      c = s_[i_++];
      switch (c) {
        case 'n':
          out += '\n';
          break;
        case 't':
          out += '\t';
          break;
        case 'r':
          out += '\r';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'u':
          if (i_ + 4 > s_.size()) bad("short \\u escape");
          utf8(static_cast<unsigned>(std::stoul(s_.substr(i_, 4), nullptr, 16)), out);
          i_ += 4;
          break;
        default:
          out += c;
      }
    }
    if (i_ >= s_.size()) bad("unterminated string");
    ++i_;
    return out;
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace

Json parseJson(const std::string& line) {
  return Parser(line).document();
}

void Fnv1a::add(const std::string& s) {
  for (const unsigned char c : s) {
    h_ ^= c;
    h_ *= 1099511628211ull;
  }
}

std::string Fnv1a::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", h_);
  return buf;
}

std::string hashFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  Fnv1a h;
  std::string buf(1 << 16, '\0');
  while (in) {
    in.read(&buf[0], static_cast<std::streamsize>(buf.size()));
    h.add(buf.substr(0, static_cast<std::size_t>(in.gcount())));
  }
  return h.hex();
}

}  // namespace opspace::sweep
