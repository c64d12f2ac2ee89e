#include "scene/json_place.h"

#include <algorithm>

#include "base/input_error.h"
#include "scene/json_nesting.h"

namespace scene {
namespace {

// 1-based line and column of the 1-based byte `position`, as an editor shows them.
std::string line_and_column(const std::string& text, size_t position) {
    const std::string_view before(text.data(), std::min(std::max<size_t>(position, 1) - 1, text.size()));
    const size_t newline = before.rfind('\n');
    const auto line = 1 + std::count(before.begin(), before.end(), '\n');
    const size_t column = newline == std::string_view::npos ? before.size() + 1 : before.size() - newline;
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

} // namespace

nlohmann::json parse_json_document(const std::string& text, const std::string& name, int max_nesting) {
    if (json_nests_deeper_than(text, max_nesting))
        throw base::InputError(name + ": nested deeper than " + std::to_string(max_nesting) + " levels");
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& error) {
        // error.byte is the 1-based position of the character that broke the parse.
        throw base::InputError(name + ": invalid JSON at " + line_and_column(text, error.byte));
    } catch (const nlohmann::json::out_of_range&) {
        throw base::InputError(name + ": number out of range"); // e.g. 1e400: nlohmann reports no position
    }
}

std::string type_mismatch(std::string_view what, const nlohmann::json& value) {
    return "expected " + std::string(what) + ", got " + value.type_name();
}

JsonPlace JsonPlace::key(std::string_view key) const {
    return {file_, path_.empty() ? std::string(key) : path_ + "." + std::string(key)};
}

JsonPlace JsonPlace::index(size_t i) const {
    return {file_, path_ + "[" + std::to_string(i) + "]"};
}

void JsonPlace::fail(std::string_view problem) const {
    throw base::InputError(file_ + ": " + (path_.empty() ? "" : path_ + ": ") + std::string(problem));
}

const nlohmann::json& JsonPlace::object(const nlohmann::json& value) const {
    if (!value.is_object())
        fail(type_mismatch("an object", value));
    return value;
}

const nlohmann::json& JsonPlace::array(const nlohmann::json& value) const {
    if (!value.is_array())
        fail(type_mismatch("an array", value));
    return value;
}

double JsonPlace::number(const nlohmann::json& value) const {
    if (!value.is_number())
        fail(type_mismatch("a number", value));
    return value.get<double>();
}

bool JsonPlace::boolean(const nlohmann::json& value) const {
    if (!value.is_boolean())
        fail(type_mismatch("a boolean", value));
    return value.get<bool>();
}

std::string JsonPlace::string(const nlohmann::json& value) const {
    if (!value.is_string())
        fail(type_mismatch("a string", value));
    return value.get<std::string>();
}

void JsonPlace::known_keys(const nlohmann::json& value, std::initializer_list<std::string_view> keys) const {
    for (const auto& member : value.items()) {
        const bool known = std::find(keys.begin(), keys.end(), member.key()) != keys.end();
        key(member.key()).require(known, "unknown key");
    }
}

} // namespace scene
