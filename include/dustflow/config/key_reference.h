#pragma once
// The configuration reference, generated from the key tables (config_keys.h): every key of
// every section with its default (the struct's initialiser), unit, range and one-line doc.
// `dustflow check --keys` prints it; the documentation build includes it (docs/configuration.md).
#include <string>

#include "dustflow/config/config_keys.h"

namespace dustflow {

/// A key's value as TOML text: 2, 1e-08, "auto", [0.1, 1], true; "" when it has none.
std::string keyValueText(const KeyValue& v);

/// The accepted values of a key beyond its type: "> 0", "[1, 10]", `"a"`, `"b"`; "" when any.
std::string keyRangeText(const KeyInfo& k);

/// One Markdown table per section: | `section.key` | default | unit | range | meaning |.
std::string keyReferenceMarkdown();

/// A JSON array of {section, key, kind, default, unit, range, choices, doc} objects; the
/// default is a JSON value (null when the key has none), the range's open bounds are null.
std::string keyReferenceJson();

}  // namespace dustflow
