// ray_syntax.h: the syntax of "SBT-raytracer" .ray files (docs/ray-format.md), read into a
// generic tree that both generations of the format fit.
//
// The course's two parsers disagree on the syntax (the older "G1" dictionary parser wants
// `material { ... }` and `;` between fields, the newer "G2" tokenizer parser `material = { ... }`,
// bare `gennormals;` and `{ ... }` groups), so this reads the union of both into RayValues and
// ray_loader.cpp gives them meaning. The lexical rules are G2's, also accepting `+`, `E` and a
// leading `.` in numbers. The first problem found is an InputError with its line and column.
#pragma once

#include <string>
#include <vector>

namespace rayster {

struct RayPos {
  int line = 0, column = 0;  // 1-based; column in bytes
};
std::string to_string(RayPos pos);  // "line 12, column 5"

struct RayField;

// One value of the tree: `3.5`, `sphere`, `"file.bmp"`, `( ... )`, `{ ... }`, or a name
// followed by a tuple or block (`map("x.bmp")`, `sphere { ... }`, `translate( ... )`).
struct RayValue {
  enum class Kind { Number, Word, String, Tuple, Block, Call };
  Kind kind = Kind::Number;
  RayPos pos;
  double number = 0.0;
  std::string text;              // Word, String, Call: the word or the name
  std::vector<RayValue> items;   // Tuple: its elements; Call: one, the tuple or block
  std::vector<RayField> fields;  // Block: its entries in file order

  bool is(Kind k) const { return kind == k; }
  bool is_name() const { return kind == Kind::Word || kind == Kind::String; }
};

// One entry of a block (or of the file's top level). The forms:
//   key = value        equals, has_value    (a field; G2 `material = {...}` at top level)
//   key { ... }        has_value (a Block)  (a named block: `sphere { ... }`, G1 `material {}`)
//   key ( ... )        has_value (a Tuple)  (a transform: `translate(1, 2, 3, sphere {})`)
//   key word           has_value (a Word)   (G2's `name foo;` inside a material)
//   key                neither              (a bare flag: G2's `gennormals;`)
//   { ... }            key "", a Block      (a G2 group)
struct RayField {
  std::string key;
  RayPos pos;
  bool equals = false;
  bool has_value = false;
  RayValue value;
};

struct RaySyntax {
  double version = 0.0;
  RayPos version_pos;
  bool header_first = true;   // the file's first bytes are `SBT-raytracer` (G1 requires it)
  std::vector<RayField> top;  // the top-level entries
  std::vector<RayPos> missing_semicolons;  // entries not followed by `;` (legal only in G2)
};

// Whether `text` starts (after white space and comments) with the word `SBT-raytracer`.
bool starts_with_ray_header(const std::string& text);

// Reads the whole file; `file` names it in messages.
RaySyntax parse_ray_syntax(const std::string& text, const std::string& file);

}  // namespace rayster
