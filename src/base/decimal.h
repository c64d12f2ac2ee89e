// Whole numbers as a command line or an environment variable writes them: ASCII digits and
// nothing else (no sign, no spaces), parsed without std::regex or locale.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>

namespace base {

// The value of 1 to max_digits (at most 9) digits; nullopt for anything else.
inline std::optional<uint32_t> parse_digits(std::string_view text, size_t max_digits) {
    if (text.empty() || text.size() > max_digits || max_digits > 9)
        return std::nullopt;
    uint32_t value = 0;
    for (char c : text) {
        if (c < '0' || c > '9')
            return std::nullopt;
        value = value * 10 + uint32_t(c - '0');
    }
    return value;
}

// "AxB", "A/B": two parse_digits around one separator.
inline std::optional<std::pair<uint32_t, uint32_t>> parse_digit_pair(std::string_view text, char separator,
                                                                      size_t max_digits) {
    const size_t at = text.find(separator);
    if (at == std::string_view::npos)
        return std::nullopt;
    const std::optional<uint32_t> first = parse_digits(text.substr(0, at), max_digits);
    const std::optional<uint32_t> second = parse_digits(text.substr(at + 1), max_digits);
    if (!first || !second)
        return std::nullopt;
    return std::pair{*first, *second};
}

} // namespace base
