#include "scene/import/gltf/nodes.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/eval/skinning.h"

namespace scene::gltf {

namespace {

NodeRest rest_transform(const tinygltf::Node& node, int parent) {
    NodeRest rest;
    rest.parent = parent;
    if (node.matrix.size() == 16) {
        rest.has_matrix = true;
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                rest.matrix[c][r] = float(node.matrix[size_t(c * 4 + r)]); // glTF stores column-major
            }
        }
        return rest;
    }
    if (node.translation.size() == 3) {
        rest.translation = glm::vec3(float(node.translation[0]), float(node.translation[1]), float(node.translation[2]));
    }
    if (node.rotation.size() == 4) {
        // glTF quaternions are (x, y, z, w); glm's constructor takes w first.
        rest.rotation = glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                                  float(node.rotation[2]));
    }
    if (node.scale.size() == 3) {
        rest.scale = glm::vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2]));
    }
    return rest;
}

// Every node (in the scene or not), each after its parent: the order animation evaluates them in.
std::vector<uint32_t> parents_first(const tinygltf::Model& model, const std::vector<int>& parent) {
    std::vector<uint32_t> order;
    order.reserve(parent.size());
    std::vector<size_t> stack;
    for (size_t i = 0; i < parent.size(); ++i) {
        if (parent[i] == -1) {
            stack.push_back(i);
        }
    }
    while (!stack.empty()) {
        size_t node = stack.back();
        stack.pop_back();
        order.push_back(uint32_t(node));
        for (int child : model.nodes[node].children) {
            stack.push_back(size_t(child));
        }
    }
    return order;
}

// parent[i] for every node, -1 for roots; rejects a second parent and cycles.
std::vector<int> node_parents(const Context& ctx, const tinygltf::Model& model) {
    const size_t n = model.nodes.size();
    std::vector<int> parent(n, -1);
    for (size_t i = 0; i < n; ++i) {
        for (int child : model.nodes[i].children) {
            if (parent[size_t(child)] != -1) {
                ctx.fail(item("nodes", size_t(child)), "has two parents (nodes " +
                                                           std::to_string(parent[size_t(child)]) + " and " +
                                                           std::to_string(i) + ")");
            }
            parent[size_t(child)] = int(i);
        }
    }
    // With one parent each, a node unreachable from the parentless nodes lies on (or under) a cycle.
    std::vector<bool> reached(n, false);
    for (uint32_t node : parents_first(model, parent)) {
        reached[node] = true;
    }
    for (size_t i = 0; i < n; ++i) {
        if (!reached[i]) {
            ctx.fail(item("nodes", i), "is part of a cycle in the node hierarchy");
        }
    }
    return parent;
}

std::vector<size_t> scene_roots(const Context& ctx, const tinygltf::Model& model,
                                const std::vector<int>& parent) {
    std::vector<size_t> roots;
    int scene = model.defaultScene >= 0 ? model.defaultScene : model.scenes.empty() ? -1 : 0;
    if (scene < 0) {
        for (size_t i = 0; i < parent.size(); ++i) {
            if (parent[i] == -1) {
                roots.push_back(i);
            }
        }
        return roots;
    }
    for (int node : model.scenes[size_t(scene)].nodes) {
        if (parent[size_t(node)] != -1) {
            ctx.fail(item("scenes", size_t(scene)) + ".nodes",
                     "node " + std::to_string(node) + " is not a root (its parent is node " +
                         std::to_string(parent[size_t(node)]) + ")");
        }
        roots.push_back(size_t(node));
    }
    return roots;
}

void add_light(const tinygltf::Model& model, const tinygltf::Node& node, const glm::mat4& world, Model& out) {
    auto ext = node.extensions.find("KHR_lights_punctual");
    if (ext == node.extensions.end() || !ext->second.Has("light")) {
        return;
    }
    const tinygltf::Light& src = model.lights[size_t(ext->second.Get("light").GetNumberAsInt())];
    Light light;
    light.name = src.name;
    light.type = src.type == "directional" ? LightType::Directional
                 : src.type == "spot"      ? LightType::Spot
                                           : LightType::Point;
    glm::vec3 color(1.0f);
    if (src.color.size() == 3) {
        color = glm::vec3(float(src.color[0]), float(src.color[1]), float(src.color[2]));
    }
    light.color = color * float(src.intensity);
    light.position = glm::vec3(world[3]);
    glm::vec3 dir = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f); // lights shine down local -Z
    light.direction = glm::dot(dir, dir) > 0.0f ? glm::normalize(dir) : glm::vec3(0.0f, 0.0f, -1.0f);
    light.range = float(src.range);
    light.inner_cone_deg = float(glm::degrees(src.spot.innerConeAngle));
    light.outer_cone_deg = float(glm::degrees(src.spot.outerConeAngle));
    out.lights.push_back(light);
}

void add_camera(const tinygltf::Model& model, const tinygltf::Node& node, const glm::mat4& world,
                Model& out) {
    if (node.camera < 0) {
        return;
    }
    const tinygltf::Camera& src = model.cameras[size_t(node.camera)];
    if (src.type != "perspective") {
        return; // orthographic cameras have no place in the Phong viewer's perspective camera
    }
    Camera camera;
    camera.name = src.name;
    camera.world = world;
    camera.yfov_deg = float(glm::degrees(src.perspective.yfov));
    camera.znear = float(src.perspective.znear);
    camera.zfar = float(src.perspective.zfar);
    out.cameras.push_back(camera);
}

} // namespace

void build_scene(const Context& ctx, const tinygltf::Model& model,
                 const std::vector<std::vector<uint32_t>>& mesh_primitives, uint64_t max_drawn_vertices,
                 Model& out) {
    uint64_t drawn_vertices = 0;
    std::vector<int> parent = node_parents(ctx, model);
    out.rig.nodes.reserve(model.nodes.size());
    for (size_t i = 0; i < model.nodes.size(); ++i) {
        out.rig.nodes.push_back(rest_transform(model.nodes[i], parent[i]));
    }
    out.rig.parents_first = parents_first(model, parent);
    std::vector<glm::mat4> world(model.nodes.size(), glm::mat4(1.0f));
    std::vector<size_t> stack = scene_roots(ctx, model, parent);
    while (!stack.empty()) {
        size_t index = stack.back();
        stack.pop_back();
        const tinygltf::Node& node = model.nodes[index];
        // Scene roots are parentless, so a node's parent is always placed before it is popped.
        glm::mat4 parent_world = parent[index] >= 0 ? world[size_t(parent[index])] : glm::mat4(1.0f);
        world[index] = parent_world * local_matrix(out.rig.nodes[index]);
        if (node.mesh >= 0) {
            bool mirrored = glm::determinant(glm::mat3(world[index])) < 0.0f;
            for (uint32_t prim : mesh_primitives[size_t(node.mesh)]) {
                drawn_vertices += out.primitives[prim].index_count;
                if (drawn_vertices > max_drawn_vertices) {
                    ctx.fail("nodes[" + std::to_string(index) + "].mesh",
                             "the scene draws more than " + std::to_string(max_drawn_vertices) +
                                 " vertices a frame with this node (a mesh is drawn again by every node "
                                 "that uses it)");
                }
                out.draws.push_back(Draw{prim, world[index], mirrored, uint32_t(index)});
            }
        }
        add_light(model, node, world[index], out);
        add_camera(model, node, world[index], out);
        for (int child : node.children) {
            stack.push_back(size_t(child));
        }
    }
    out.node_count = uint32_t(model.nodes.size());
    out.mesh_count = uint32_t(model.meshes.size());
    out.bounds = draw_bounds(out, {}); // skinned draws are bounded again once their skins are read
}

} // namespace scene::gltf
