#pragma once
/// \file
/// Counting and cutting UTF-8 text by characters (code points), not bytes: a title or a
/// reason cut short must not end in half a "³" or "…".

#include <cstddef>
#include <string>

namespace lc3sim {

/// True for a byte that continues a UTF-8 sequence (10xxxxxx).
inline bool IsUtf8Continuation(char byte) {
  return (static_cast<unsigned char>(byte) & 0xC0) == 0x80;
}

/// The number of code points of `text`.
inline size_t Utf8Length(const std::string& text) {
  size_t length = 0;
  for (char byte : text) length += !IsUtf8Continuation(byte);
  return length;
}

/// The first `chars` code points of `text` (all of it when shorter).
inline std::string Utf8Prefix(const std::string& text, size_t chars) {
  size_t end = 0, seen = 0;
  while (end < text.size()) {
    if (!IsUtf8Continuation(text[end]) && seen++ == chars) break;
    ++end;
  }
  return text.substr(0, end);
}

}  // namespace lc3sim
