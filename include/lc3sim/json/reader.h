#pragma once
/// \file
/// Reading the JSON files lc3sim writes (metrics.json, batch.json, baseline.json,
/// claims.json) and writing them in one format. A file is checked for its nesting depth by
/// a cheap scan before it is parsed (the parser recurses), and every value is read through
/// a Value that knows its file and field path, so that a wrong type or a missing key is an
/// InputError `file:line: field.path: expected an integer, got "x"`.

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace lc3sim::json {

/// A parsed JSON document; objects keep the order of their keys.
using Document = nlohmann::ordered_json;

/// Deepest nesting of arrays and objects a file may have [levels].
inline constexpr int kMaxDepth = 64;

/// Throws InputError `file:line: JSON nested deeper than 64 levels` when `text` nests
/// arrays and objects deeper than `max_depth`, and `file:line: path: duplicate key (also on
/// line N)` for a key an object holds twice (JSON's parsers keep one of the two silently);
/// does not parse. Linear in the text size.
void CheckStructure(const std::string& text, const std::string& file, int max_depth = kMaxDepth);

/// Parses `text` (after CheckStructure). Throws InputError naming `file` and the line of a
/// syntax error.
Document Parse(const std::string& text, const std::string& file);

/// Reads and parses the regular file `path`. Throws InputError naming it when it cannot be
/// opened, is not a regular file, nests too deep or is malformed.
Document ReadFile(const std::string& path);

/// The line of the field `path` (as Value names it: "runs[0].id", "" for the document) in
/// the JSON file `file`, found by scanning it again: for errors found after parsing. 0 when
/// the file cannot be read or has no such field.
int FieldLine(const std::string& file, const std::string& path);

/// The text lc3sim writes for a document: two-space indentation and a final newline.
std::string ToText(const Document& document);

/// One value of a parsed document with the file it came from and its field path
/// ("chains.arm.violations.true.position", "joints[2]"). Every accessor checks the type
/// and throws InputError `file: path: expected …, got …` otherwise. Refers to the
/// document, which must outlive it.
class Value {
 public:
  Value(const Document& document, std::string file) : Value(document, std::move(file), "") {}

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  /// True when this is an object with the member `key`; InputError when not an object.
  bool Has(const std::string& key) const;
  /// The member `key` of this object; InputError "missing" when absent.
  Value operator[](const std::string& key) const;
  /// The members of this object, in file order.
  std::vector<std::pair<std::string, Value>> Members() const;
  /// The elements of this array.
  std::vector<Value> Items() const;

  bool IsNull() const { return value_->is_null(); }
  bool IsBool() const { return value_->is_boolean(); }
  /// A number without fraction or exponent.
  bool IsInteger() const { return value_->is_number_integer(); }
  bool IsNumber() const { return value_->is_number(); }
  bool Bool() const;
  /// An integer (no fraction, no exponent) in [min, max].
  std::int64_t Integer(std::int64_t min = std::numeric_limits<std::int64_t>::min(),
                       std::int64_t max = std::numeric_limits<std::int64_t>::max()) const;
  double Number() const;
  /// A number, or null read as NaN (lc3sim writes a non-finite number as null).
  double NumberOrNull() const;
  std::string String() const;
  /// A string, or null read as "".
  std::string StringOrNull() const;
  std::vector<std::string> Strings() const;
  /// An array of numbers or nulls (NaN).
  std::vector<double> NumbersOrNull() const;

  /// Throws InputError `file:line: path: problem` (the line found again from the file).
  [[noreturn]] void Fail(const std::string& problem) const;
  /// Throws InputError `file:line: path: expected <what>, got <this value>`.
  [[noreturn]] void Expected(const std::string& what) const;

 private:
  Value(const Document& value, std::string file, std::string path)
      : value_(&value), file_(std::move(file)), path_(std::move(path)) {}
  /// The line of this value in its file (0 when it cannot be read again).
  int LineInFile() const;

  const Document* value_;
  std::string file_;
  std::string path_;
};

}  // namespace lc3sim::json
