// The one way vkphong reads the JSON files people write or tools export (glTF documents, scene
// files, batch job files): every problem is one line "FILE: PATH: problem", PATH the value's
// place in the document ("points[1].linear", "jobs[2].size"; empty at the root), and a value of
// the wrong type always reads "expected WHAT, got TYPE", a key the format lacks "unknown key".
#pragma once
#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace scene {

// The document in `text`, read from the file `name`: more than `max_nesting` levels of brackets
// are refused before parsing (what consumes a value may recurse per level), and a problem is one
// InputError, "NAME: nested deeper than N levels", "NAME: invalid JSON at line L, column C" or
// "NAME: number out of range".
nlohmann::json parse_json_document(const std::string& text, const std::string& name, int max_nesting);

// "expected WHAT, got TYPE" for a value that is not what its place holds ("expected a number, got
// string").
std::string type_mismatch(std::string_view what, const nlohmann::json& value);

// A place in a JSON file, to report at.
class JsonPlace {
public:
    JsonPlace(std::string file, std::string path = {}) : file_(std::move(file)), path_(std::move(path)) {}

    JsonPlace key(std::string_view key) const;
    JsonPlace index(size_t i) const;
    const std::string& path() const { return path_; }

    [[noreturn]] void fail(std::string_view problem) const;
    void require(bool ok, std::string_view problem) const {
        if (!ok)
            fail(problem);
    }

    // Each fails with type_mismatch unless `value` has the type, and returns the value.
    const nlohmann::json& object(const nlohmann::json& value) const;
    const nlohmann::json& array(const nlohmann::json& value) const;
    double number(const nlohmann::json& value) const;
    bool boolean(const nlohmann::json& value) const;
    std::string string(const nlohmann::json& value) const;

    // Fails at the first key of the object `value` that is not in `keys`.
    void known_keys(const nlohmann::json& value, std::initializer_list<std::string_view> keys) const;

private:
    std::string file_;
    std::string path_;
};

} // namespace scene
