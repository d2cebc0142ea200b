// ray_syntax.cpp: the .ray lexer and the parser of the generic tree (ray_syntax.h).
#include "common/ray_syntax.h"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>

#include "common/error.h"

namespace rayster {

std::string to_string(RayPos pos) {
  return fmt::format("line {}, column {}", pos.line, pos.column);
}

namespace {

bool is_letter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_word_char(char c) {
  return is_letter(c) || is_digit(c) || c == '-';
}
bool is_number_start(char c) {
  return is_digit(c) || c == '-' || c == '.' || c == '+';
}
bool is_number_char(char c) {
  return is_digit(c) || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}
bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

struct Token {
  enum class Kind { Word, String, Number, Punct, End };
  Kind kind = Kind::End;
  std::string_view text;  // Word, Number: the text; String: without the quotes; Punct: the char
  double number = 0.0;
  RayPos pos;

  bool punct(char c) const { return kind == Kind::Punct && text[0] == c; }
};

// How a message names a token: "'}'", "the word sphere", "the number 3", "the end of the file".
std::string describe(const Token& t) {
  switch (t.kind) {
    case Token::Kind::Word:
      return fmt::format("the word \"{}\"", t.text);
    case Token::Kind::String:
      return fmt::format("the string \"{}\"", t.text);
    case Token::Kind::Number:
      return fmt::format("the number {}", t.text);
    case Token::Kind::Punct:
      return fmt::format("'{}'", t.text);
    case Token::Kind::End:
      break;
  }
  return "the end of the file";
}

class Lexer {
 public:
  Lexer(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  [[noreturn]] void fail(RayPos pos, const std::string& problem) const {
    throw InputError(file_, to_string(pos), problem);
  }

  // Skips white space and comments; true when anything was skipped.
  bool skip_blank() {
    const std::size_t start = i_;
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '\n') {
        ++i_;
        ++line_;
        line_start_ = i_;
      } else if (is_space(c)) {
        ++i_;
      } else if (c == '/' && i_ + 1 < text_.size() && text_[i_ + 1] == '/') {
        while (i_ < text_.size() && text_[i_] != '\n') ++i_;
      } else if (c == '/' && i_ + 1 < text_.size() && text_[i_ + 1] == '*') {
        const RayPos opened = pos();
        i_ += 2;
        while (i_ < text_.size() &&
               !(text_[i_] == '*' && i_ + 1 < text_.size() && text_[i_ + 1] == '/')) {
          if (text_[i_] == '\n') {
            ++line_;
            line_start_ = i_ + 1;
          }
          ++i_;
        }
        if (i_ >= text_.size())
          fail(opened,
               "unterminated comment: this /* has no closing */ before the end of the file");
        i_ += 2;
      } else {
        break;
      }
    }
    return i_ != start;
  }

  Token next() {
    skip_blank();
    Token t;
    t.pos = pos();
    if (i_ >= text_.size()) return t;
    const char c = text_[i_];
    const std::size_t start = i_;
    if (is_letter(c)) {
      while (i_ < text_.size() && is_word_char(text_[i_])) ++i_;
      t.kind = Token::Kind::Word;
      t.text = std::string_view(text_).substr(start, i_ - start);
    } else if (is_number_start(c)) {
      while (i_ < text_.size() && is_number_char(text_[i_])) ++i_;
      t.kind = Token::Kind::Number;
      t.text = std::string_view(text_).substr(start, i_ - start);
      t.number = to_number(t);
    } else if (c == '"') {
      ++i_;
      while (i_ < text_.size() && text_[i_] != '"' && text_[i_] != '\n') ++i_;
      if (i_ >= text_.size() || text_[i_] != '"')
        fail(t.pos, "unterminated string: this \" has no closing \" on its line");
      t.kind = Token::Kind::String;
      t.text = std::string_view(text_).substr(start + 1, i_ - start - 1);
      ++i_;
    } else if (c == '(' || c == ')' || c == '{' || c == '}' || c == ',' || c == '=' || c == ';') {
      ++i_;
      t.kind = Token::Kind::Punct;
      t.text = std::string_view(text_).substr(start, 1);
    } else if (c == '/') {
      fail(t.pos, "a lone '/' (comments are // to the end of the line or /* ... */)");
    } else {
      const unsigned byte = static_cast<unsigned char>(c);
      fail(t.pos, byte >= 32 && byte < 127 ? fmt::format("unexpected character '{}'", c)
                                           : fmt::format("unexpected byte 0x{:02x}", byte));
    }
    return t;
  }

 private:
  RayPos pos() const { return RayPos{line_, int(i_ - line_start_) + 1}; }

  double to_number(const Token& t) const {
    std::string_view s = t.text;
    if (s.size() > 1 && s[0] == '+') s.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec == std::errc::result_out_of_range ||
        (ec == std::errc() && std::abs(value) > double(std::numeric_limits<float>::max())))
      fail(t.pos, fmt::format("the number {} is too large (a float holds at most {:g})", t.text,
                              std::numeric_limits<float>::max()));
    if (ec != std::errc() || end != s.data() + s.size())
      fail(t.pos, fmt::format("bad number \"{}\" (expected digits with an optional sign, "
                              "point and exponent, like -0.5 or 1e-3)",
                              t.text));
    return value;
  }

  const std::string& text_;
  const std::string& file_;
  std::size_t i_ = 0;
  int line_ = 1;
  std::size_t line_start_ = 0;
};

// Deeper nesting than this is not a scene but a mistake (and would exhaust the stack).
constexpr int kMaxDepth = 256;

class Parser {
 public:
  Parser(const std::string& text, const std::string& file) : lexer_(text, file) {}

  RaySyntax file() {
    RaySyntax syntax;
    syntax.header_first = !lexer_.skip_blank();
    next();
    if (cur_.kind != Token::Kind::Word || cur_.text != "SBT-raytracer")
      fail("expected the header \"SBT-raytracer 1.0\" at the start of the file");
    next();
    if (cur_.kind != Token::Kind::Number)
      fail("expected the version number after SBT-raytracer (1.0 or 1.1)");
    syntax.version = cur_.number;
    syntax.version_pos = cur_.pos;
    if (!(cur_.number > 0.0 && cur_.number <= 1.1 + 1e-9))
      fail(fmt::format("version {} is not supported (1.0 or 1.1)", cur_.text));
    next();
    syntax.top = entries(/*top*/ true, RayPos{});
    syntax.missing_semicolons = std::move(missing_semicolons_);
    return syntax;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    lexer_.fail(cur_.pos, fmt::format("{}, got {}", problem, describe(cur_)));
  }
  void next() { cur_ = lexer_.next(); }
  void expect(char c, const std::string& what) {
    if (!cur_.punct(c)) fail(fmt::format("expected '{}' {}", c, what));
    next();
  }

  struct Depth {
    explicit Depth(Parser& p) : p_(p) {
      if (++p_.depth_ > kMaxDepth)
        p_.fail(fmt::format("blocks and tuples nested more than {} deep", kMaxDepth));
    }
    ~Depth() { --p_.depth_; }
    Parser& p_;
  };

  // Entries up to the closing '}' of a block (or the end of the file at the top level).
  std::vector<RayField> entries(bool top, RayPos opened) {
    std::vector<RayField> fields;
    while (true) {
      if (cur_.punct(';')) {
        next();
        continue;
      }
      if (top && cur_.kind == Token::Kind::End) break;
      if (!top && cur_.punct('}')) break;
      if (!top && cur_.kind == Token::Kind::End)
        fail(fmt::format("expected '}}' to close the block opened at {}", to_string(opened)));
      RayField f;
      f.pos = cur_.pos;
      if (cur_.kind == Token::Kind::Word) {
        f.key = std::string(cur_.text);
        next();
        if (cur_.punct('=')) {
          next();
          f.equals = true;
          f.has_value = true;
          f.value = value();
        } else if (cur_.punct('{') || cur_.punct('(') || cur_.kind == Token::Kind::Word ||
                   cur_.kind == Token::Kind::String) {
          f.has_value = true;
          f.value = value();
        } else if (!(cur_.punct(';') || cur_.punct('}') || cur_.kind == Token::Kind::End)) {
          fail(fmt::format("expected '=', '{{' or '(' after \"{}\"", f.key));
        }
      } else if (cur_.punct('{')) {
        f.has_value = true;
        f.value = value();
      } else {
        fail(top ? "expected a block (camera, point_light, material, sphere, translate, ...)"
                 : "expected a field name or '}'");
      }
      fields.push_back(std::move(f));
      if (cur_.punct(';'))
        next();
      else if (!(cur_.punct('}') || cur_.kind == Token::Kind::End))
        missing_semicolons_.push_back(cur_.pos);
    }
    return fields;
  }

  RayValue value() {
    const Depth depth(*this);
    RayValue v;
    v.pos = cur_.pos;
    switch (cur_.kind) {
      case Token::Kind::Number:
        v.kind = RayValue::Kind::Number;
        v.number = cur_.number;
        next();
        return v;
      case Token::Kind::String:
        v.kind = RayValue::Kind::String;
        v.text = std::string(cur_.text);
        next();
        return v;
      case Token::Kind::Word:
        v.text = std::string(cur_.text);
        next();
        if (cur_.punct('(') || cur_.punct('{')) {
          v.kind = RayValue::Kind::Call;
          v.items.push_back(value());
        } else {
          v.kind = RayValue::Kind::Word;
        }
        return v;
      default:
        break;
    }
    if (cur_.punct('(')) {
      v.kind = RayValue::Kind::Tuple;
      next();
      if (cur_.punct(')')) {
        next();
        return v;
      }
      while (true) {
        v.items.push_back(value());
        if (cur_.punct(')')) break;
        expect(',', fmt::format("or ')' in the list opened at {}", to_string(v.pos)));
      }
      next();
      return v;
    }
    if (cur_.punct('{')) {
      v.kind = RayValue::Kind::Block;
      next();
      v.fields = entries(/*top*/ false, v.pos);
      next();  // the '}'
      return v;
    }
    fail("expected a value (a number, a name, a \"string\", '(' or '{')");
  }

  Lexer lexer_;
  Token cur_;
  int depth_ = 0;
  std::vector<RayPos> missing_semicolons_;
};

}  // namespace

bool starts_with_ray_header(const std::string& text) {
  try {
    std::string dummy;
    Lexer lexer(text, dummy);
    lexer.skip_blank();
    const Token t = lexer.next();
    return t.kind == Token::Kind::Word && t.text == "SBT-raytracer";
  } catch (const InputError&) {
    return false;
  }
}

RaySyntax parse_ray_syntax(const std::string& text, const std::string& file) {
  return Parser(text, file).file();
}

}  // namespace rayster
