#pragma once
// Limits checked on a configuration text before it is handed to the TOML parser, so that a
// hostile file fails clearly (exit 2) instead of exhausting the stack or the memory
// (docs/reliability.md): its size, and the nesting depth of its keys, tables and arrays.
#include <cstddef>
#include <string>

namespace dustflow {

inline constexpr std::size_t kMaxConfigBytes = 16u << 20;  // 16 MiB
inline constexpr int kMaxTomlNesting = 32;                 // dotted-key parts, [ and { levels

/// Throws InputError naming `origin` and the line if the deepest nesting of `text` (dotted key
/// parts of a table header or key, plus open [ and { of values; quoted strings and comments
/// skipped) exceeds kMaxTomlNesting, or the text exceeds kMaxConfigBytes.
void checkTomlLimits(const std::string& text, const std::string& origin);

}  // namespace dustflow
