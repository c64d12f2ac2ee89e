// The scene options' values that are checked without a device or a model: the command line's
// validators and a batch job's fields go through the same functions, so both give one message.
#pragma once
#include <string>

#include <vulkan/vulkan.h>

#include "scene/config/scene_config.h"

namespace app {

// A --debug view's name; throws base::InputError "--debug: unknown view ...".
scene::DebugView parse_debug_view(const std::string& name);
// "{normals,tangents,...}": the names, as --help shows them.
std::string debug_view_names();

// Throws base::InputError "--shadows: ..." unless `choice` is on, off or a list of light kinds.
void check_shadow_choice(const std::string& choice);

// WxH with both in 1..16384; throws base::InputError "--size: ...".
VkExtent2D parse_size(const std::string& text);

} // namespace app
