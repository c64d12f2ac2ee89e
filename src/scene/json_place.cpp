#include "scene/json_place.h"

#include <algorithm>

#include "base/input_error.h"

namespace scene {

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
