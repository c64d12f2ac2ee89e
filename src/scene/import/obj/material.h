// MTL materials -> scene::Material with Phong inputs (docs/lighting.md, "From OBJ materials"), and
// one image record per distinct map file they name.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <tiny_obj_loader.h>

#include "scene/model.h"
#include "scene/import/model_folder.h"
#include "scene/import/obj/scan.h"

namespace scene::obj {

// One MTL file that tinyobjloader read; its materials follow the previous file's in its list.
struct MtlFile {
    std::string name;                      // file name, for messages
    std::filesystem::path folder;          // the mtllib path's folder, relative to the model's
    std::vector<MtlStatements> statements; // one per material, in tinyobjloader's order
};

// Where image i's bytes are: nullopt when the map's path leaves the model's folder (refused).
// mtl and use name its first use ("m.mtl", "material 'm': map_Kd") for messages.
struct ImageSource {
    std::optional<std::filesystem::path> file;
    std::string written; // the path as the MTL file wrote it
    std::string mtl;
    std::string use;
};

// Appends out.materials (one per tinyobjloader material), out.images and out.textures (one per
// distinct map file; a file used twice is read once). Map paths are relative to their MTL file's
// folder and resolved in the model's folder. Fails on a non-finite -bm.
std::vector<ImageSource> build_materials(const std::vector<tinyobj::material_t>& materials,
                                         const std::vector<MtlFile>& files, const import::ModelFolder& folder,
                                         Model& out);

// The PBR inputs of a Phong material (docs/lighting.md, "PBR inputs of other materials"): a
// dielectric whose specular colour is Ks and whose roughness gives its exponent back.
void set_pbr_from_phong(Material& material);

} // namespace scene::obj
