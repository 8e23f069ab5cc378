// Status and error descriptions as constant tables (grbl's errors.c style): one row per code,
// looked up by a linear scan — the tables are short and only read to word a message.
#pragma once
#include <cstddef>

namespace burin {

template <class Key>
struct TextRow {
  Key key;
  const char* text;
};

// The text of `key` in `table`, or `fallback` if the table has no such row.
template <class Key, std::size_t N>
constexpr const char* text_of(const TextRow<Key> (&table)[N], Key key, const char* fallback) {
  for (const TextRow<Key>& row : table)
    if (row.key == key) return row.text;
  return fallback;
}

}  // namespace burin
