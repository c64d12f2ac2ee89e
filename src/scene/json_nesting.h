// How deeply a JSON text nests, found before any parser sees it: nlohmann's parser is iterative,
// but what consumes the result may recurse per level (tinygltf copies "extras" and "extensions"
// recursively), so hostile nesting must be refused up front, and in linear time.
#pragma once
#include <string_view>

namespace scene {

// True when brackets outside strings nest deeper than max_depth levels.
bool json_nests_deeper_than(std::string_view text, int max_depth);

} // namespace scene
