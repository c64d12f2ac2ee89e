// Names from files and folders (paths, material and node names) as the reports print them. A name
// may hold any byte but NUL: a newline in a file name could forge a PASS line in a text summary,
// and a control byte or invalid UTF-8 makes XML malformed and JSON unwritable.
#pragma once
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace app {

// Valid UTF-8 text unchanged, except that a backslash becomes "\\", tab, newline and carriage
// return "\t", "\n" and "\r", and every other control byte or byte of invalid UTF-8 "\xHH":
// one printable line that says which bytes the name had.
std::string printable(std::string_view name);

// JSON as the commands print it (indented by 2). Strings that are not valid UTF-8 have each bad
// byte replaced by U+FFFD instead of failing the whole output; valid strings are kept exactly.
std::string dump_json(const nlohmann::json& value);

} // namespace app
