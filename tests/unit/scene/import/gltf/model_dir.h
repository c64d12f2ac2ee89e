// A fresh model folder per test, for tests that write glTF files and load them.
#pragma once
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "scene/import/gltf/loader.h"

class ModelDir : public testing::Test {
protected:
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() /
        ("vkphong_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) +
         "_" + testing::UnitTest::GetInstance()->current_test_info()->name());
    void SetUp() override {
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }

    std::filesystem::path write_bytes(const std::string& name, std::span<const uint8_t> bytes) const {
        std::filesystem::path file = dir / name;
        std::ofstream(file, std::ios::binary)
            .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        return file;
    }
    std::filesystem::path write_json(const std::string& name, const nlohmann::json& doc) const {
        std::filesystem::path file = dir / name;
        std::ofstream(file) << doc.dump();
        return file;
    }
    // The InputError's message, or "(loaded)".
    static std::string error_of(const std::filesystem::path& file, const scene::LoadOptions& options = {}) {
        try {
            scene::load_gltf(file, options);
        } catch (const base::InputError& e) {
            return e.what();
        }
        return "(loaded)";
    }
};
