// Errors the user can fix (bad model, scene file, arguments): the front end prints
// "error: <what>" on one line and exits 2.
#pragma once
#include <stdexcept>
#include <string>

namespace base {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

} // namespace base
