#include "lc3sim/json/reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "lc3sim/common/input_file.h"
#include "lc3sim/common/input_error.h"

namespace lc3sim::json {
namespace {

// How a value is named in an error: short values as written, containers by their kind.
std::string Describe(const Document& value) {
  if (value.is_object()) return "an object";
  if (value.is_array()) return "an array";
  std::string text = value.dump(-1, ' ', false, nlohmann::detail::error_handler_t::replace);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

int LineOf(const std::string& text, size_t byte) {
  int line = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

}  // namespace

namespace {

// One open array or object of ScanJson(), for naming the field at the scan's position.
struct Frame {
  bool object = false;
  bool expect_key = false;               // an object's next string is a key
  bool element_pending = false;          // an array's next value character starts an element
  std::string key;                       // an object's current key
  size_t index = 0;                      // an array's current element
  std::map<std::string, int> key_lines;  // an object's keys so far, with their lines
};

std::string FramePath(const std::vector<Frame>& frames) {
  std::string path;
  for (const Frame& frame : frames) {
    if (frame.object) {
      if (!frame.key.empty()) path += (path.empty() ? "" : ".") + frame.key;
    } else {
      path += "[" + std::to_string(frame.index) + "]";
    }
  }
  return path;
}

bool IsJsonSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// One pass over the text as the parser will read it (strings and their escapes, nesting;
// nothing is validated, the parser does that), calling on_open(frames, line) before a
// '[' or '{' opens a frame and on_field(frames, line, first_line) where an object
// member's key ends or an array element begins: FramePath(frames) is then that field's
// path, and first_line the line of the same key earlier in the same object (0 if none).
// on_field returns false to end the scan. Linear in the text size.
template <typename OnOpen, typename OnField>
void ScanJson(const std::string& text, OnOpen on_open, OnField on_field) {
  std::vector<Frame> frames;
  int line = 1;
  bool in_string = false, escaped = false;
  std::string scanned;  // the string being scanned
  for (const char c : text) {
    if (c == '\n') ++line;
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
        if (!frames.empty() && frames.back().expect_key) {
          Frame& frame = frames.back();
          frame.key = scanned;
          frame.expect_key = false;
          const auto [seen, inserted] = frame.key_lines.emplace(scanned, line);
          if (!on_field(frames, line, inserted ? 0 : seen->second)) return;
        }
      }
      if (in_string) scanned += c;
      continue;
    }
    if (!frames.empty() && frames.back().element_pending && !IsJsonSpace(c) && c != ']') {
      frames.back().element_pending = false;
      if (!on_field(frames, line, 0)) return;
    }
    if (c == '"') {
      in_string = true;
      scanned.clear();
    } else if (c == '[' || c == '{') {
      on_open(frames, line);
      Frame frame;
      frame.object = c == '{';
      frame.expect_key = frame.object;
      frame.element_pending = !frame.object;
      frames.push_back(std::move(frame));
    } else if ((c == ']' || c == '}') && !frames.empty()) {
      frames.pop_back();
    } else if (c == ',' && !frames.empty()) {
      Frame& frame = frames.back();
      frame.expect_key = frame.object;
      frame.element_pending = !frame.object;
      ++frame.index;
    }
  }
}

// The line of the field `path` (as Value names it) in `text`, the root's ("") where the
// document begins; 0 where it is not found.
int LineOfField(const std::string& text, const std::string& path) {
  if (path.empty()) {
    const size_t begin = text.find_first_not_of(" \t\r\n");
    return begin == std::string::npos ? 0 : LineOf(text, begin);
  }
  int found = 0;
  ScanJson(
      text, [](const std::vector<Frame>&, int) {},
      [&](const std::vector<Frame>& frames, int line, int) {
        if (FramePath(frames) != path) return true;
        found = line;
        return false;
      });
  return found;
}

}  // namespace

void CheckStructure(const std::string& text, const std::string& file, int max_depth) {
  ScanJson(
      text,
      [&](const std::vector<Frame>& frames, int line) {
        if (static_cast<int>(frames.size()) >= max_depth) {
          throw InputError(file, line, FramePath(frames),
                           "JSON nested deeper than " + std::to_string(max_depth) + " levels");
        }
      },
      [&](const std::vector<Frame>& frames, int line, int first_line) {
        if (first_line > 0) {
          throw InputError(file, line, FramePath(frames),
                           "duplicate key (also on line " + std::to_string(first_line) +
                               "): write each key once");
        }
        return true;
      });
}

Document Parse(const std::string& text, const std::string& file) {
  CheckStructure(text, file);
  try {
    return Document::parse(text);
  } catch (const Document::parse_error& error) {
    std::string what = error.what();
    const size_t prefix = what.find("] ");
    if (prefix != std::string::npos) what = what.substr(prefix + 2);
    const int line = error.byte > 0 ? LineOf(text, error.byte - 1) : 0;
    throw InputError(file, line, "", "malformed JSON: " + what);
  } catch (const Document::exception& error) {
    // e.g. out_of_range: a number too large for a double (found by fuzzing)
    std::string what = error.what();
    const size_t prefix = what.find("] ");
    if (prefix != std::string::npos) what = what.substr(prefix + 2);
    throw InputError(file, 0, "", "malformed JSON: " + what);
  }
}

Document ReadFile(const std::string& path) {
  return Parse(ReadInputFile(path, InputLimits::kJsonBytes, "JSON"), path);
}

std::string ToText(const Document& document) { return document.dump(2) + "\n"; }

int FieldLine(const std::string& file, const std::string& path) {
  try {
    return LineOfField(ReadInputFile(file, InputLimits::kJsonBytes, "JSON"), path);
  } catch (const std::exception&) {
    return 0;  // not a file that can be read again: the error names the field alone
  }
}

// Found again from the file's text, and only for an error: parsed values carry no position.
int Value::LineInFile() const { return FieldLine(file_, path_); }

void Value::Fail(const std::string& problem) const {
  throw InputError(file_, LineInFile(), path_, problem);
}

void Value::Expected(const std::string& what) const {
  Fail("expected " + what + ", got " + Describe(*value_));
}

bool Value::Has(const std::string& key) const {
  if (!value_->is_object()) Expected("an object");
  return value_->contains(key);
}

Value Value::operator[](const std::string& key) const {
  const std::string path = path_.empty() ? key : path_ + "." + key;
  if (!Has(key)) throw InputError(file_, LineInFile(), path, "missing");  // the object's line
  return Value(value_->at(key), file_, path);
}

std::vector<std::pair<std::string, Value>> Value::Members() const {
  if (!value_->is_object()) Expected("an object");
  std::vector<std::pair<std::string, Value>> members;
  for (const auto& [key, value] : value_->items()) {
    members.emplace_back(key, Value(value, file_, path_.empty() ? key : path_ + "." + key));
  }
  return members;
}

std::vector<Value> Value::Items() const {
  if (!value_->is_array()) Expected("an array");
  std::vector<Value> items;
  for (size_t i = 0; i < value_->size(); ++i) {
    items.push_back(Value((*value_)[i], file_, path_ + "[" + std::to_string(i) + "]"));
  }
  return items;
}

bool Value::Bool() const {
  if (!value_->is_boolean()) Expected("true or false");
  return value_->get<bool>();
}

std::int64_t Value::Integer(std::int64_t min, std::int64_t max) const {
  if (value_->is_number_unsigned()) {
    const std::uint64_t value = value_->get<std::uint64_t>();
    if (value <= static_cast<std::uint64_t>(max) && static_cast<std::int64_t>(value) >= min) {
      return static_cast<std::int64_t>(value);
    }
  } else if (value_->is_number_integer()) {
    const std::int64_t value = value_->get<std::int64_t>();
    if (value >= min && value <= max) return value;
  } else {
    Expected("an integer");
  }
  Expected("an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
}

double Value::Number() const {
  if (!value_->is_number()) Expected("a number");
  return value_->get<double>();
}

double Value::NumberOrNull() const {
  if (value_->is_null()) return std::nan("");
  if (!value_->is_number()) Expected("a number or null");
  return value_->get<double>();
}

std::string Value::String() const {
  if (!value_->is_string()) Expected("a string");
  return value_->get<std::string>();
}

std::string Value::StringOrNull() const {
  if (value_->is_null()) return "";
  if (!value_->is_string()) Expected("a string or null");
  return value_->get<std::string>();
}

std::vector<std::string> Value::Strings() const {
  std::vector<std::string> strings;
  for (const Value& item : Items()) strings.push_back(item.String());
  return strings;
}

std::vector<double> Value::NumbersOrNull() const {
  std::vector<double> numbers;
  for (const Value& item : Items()) numbers.push_back(item.NumberOrNull());
  return numbers;
}

}  // namespace lc3sim::json
