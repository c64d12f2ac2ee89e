// base::InputFile: only regular files open, and nothing blocks or reads without end.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/input_file.h"

namespace {

class InputFileTest : public testing::Test {
protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() / ("vkphong-input-file-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::filesystem::path dir;
};

TEST_F(InputFileTest, ReadsARegularFileWhole) {
    std::ofstream(dir / "a.bin", std::ios::binary) << "vkphong";
    std::optional<base::InputFile> file = base::InputFile::open(dir / "a.bin");
    ASSERT_TRUE(file);
    EXPECT_EQ(file->size(), 7u);
    std::vector<uint8_t> bytes;
    ASSERT_TRUE(file->read_all(bytes));
    EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "vkphong");
}

TEST_F(InputFileTest, RefusesWhatIsNotARegularFile) {
    EXPECT_FALSE(base::InputFile::open(dir / "missing.bin"));
    EXPECT_FALSE(base::InputFile::open(dir));
    EXPECT_FALSE(base::InputFile::open("/dev/zero"));
    // A FIFO with no writer: refused at once, not waited on.
    ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
    EXPECT_FALSE(base::InputFile::open(dir / "fifo"));
}

TEST_F(InputFileTest, ReadExactlyStopsAtTheEnd) {
    std::ofstream(dir / "short.bin", std::ios::binary) << "abc";
    std::optional<base::InputFile> file = base::InputFile::open(dir / "short.bin");
    ASSERT_TRUE(file);
    uint8_t buffer[8] = {};
    EXPECT_FALSE(file->read_exactly(buffer, sizeof(buffer)));
}

} // namespace
