// base::OutputFile by what the path is: regular files and links to them are replaced
// atomically, devices and FIFOs are written in place, the rest is refused; nothing is left behind.
#include <algorithm>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "base/output_file.h"

namespace {

namespace fs = std::filesystem;

const std::vector<uint8_t> BYTES = [] {
    std::vector<uint8_t> bytes(300000); // several buffer fills
    for (size_t i = 0; i < bytes.size(); ++i)
        bytes[i] = uint8_t(i * 31 + i / 251);
    return bytes;
}();

std::vector<uint8_t> contents(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_all(const fs::path& path, const std::vector<uint8_t>& bytes = BYTES) {
    base::OutputFile file(path);
    file.write(bytes);
    file.commit();
}

// The message write_all(path) fails with, or "(written)".
std::string error_of(const fs::path& path) {
    try {
        write_all(path);
    } catch (const base::InputError& e) {
        return e.what();
    }
    return "(written)";
}

class OutputFile : public testing::Test {
protected:
    fs::path dir =
        fs::temp_directory_path() /
        ("vkphong_output_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    void SetUp() override {
        std::signal(SIGPIPE, SIG_IGN); // as vkphong does (base::install_signal_handlers)
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    // Every name in the folder: a temporary file left behind would show here.
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const fs::directory_entry& entry : fs::directory_iterator(dir))
            out.push_back(entry.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

TEST_F(OutputFile, NewAndExistingRegularFilesAreReplacedWhole) {
    write_all(dir / "a.png");
    EXPECT_EQ(contents(dir / "a.png"), BYTES);
    fs::permissions(dir / "a.png", fs::perms(0640));
    write_all(dir / "a.png", {1, 2, 3});
    EXPECT_EQ(contents(dir / "a.png"), (std::vector<uint8_t>{1, 2, 3}));
    EXPECT_EQ(fs::status(dir / "a.png").permissions(), fs::perms(0640)); // kept
    EXPECT_EQ(names(), std::vector<std::string>{"a.png"});
}

TEST_F(OutputFile, NothingIsLeftWithoutCommit) {
    write_all(dir / "a.png", {7});
    {
        base::OutputFile file(dir / "a.png");
        file.write(BYTES);
    } // a failure before commit()
    EXPECT_EQ(contents(dir / "a.png"), std::vector<uint8_t>{7});
    EXPECT_EQ(names(), std::vector<std::string>{"a.png"});
}

TEST_F(OutputFile, LinkToARegularFileReplacesTheTargetAndKeepsTheLink) {
    fs::create_directories(dir / "real");
    write_all(dir / "real" / "t.png", {1});
    fs::create_symlink("real/t.png", dir / "link.png");
    write_all(dir / "link.png");
    EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
    EXPECT_EQ(fs::read_symlink(dir / "link.png"), "real/t.png");
    EXPECT_EQ(contents(dir / "real" / "t.png"), BYTES);
    EXPECT_EQ(names(), (std::vector<std::string>{"link.png", "real"}));
    EXPECT_EQ(fs::directory_iterator(dir / "real")->path().filename(), "t.png"); // and no temporary
}

TEST_F(OutputFile, DanglingLinkIsRefused) {
    fs::create_symlink("missing/t.png", dir / "link.png");
    EXPECT_EQ(error_of(dir / "link.png"),
              (dir / "link.png").string() + ": cannot write file (it is a symbolic link to 'missing/t.png', "
                                            "which does not exist)");
    EXPECT_EQ(names(), std::vector<std::string>{"link.png"});
}

TEST_F(OutputFile, ReadOnlyFileIsRefusedEvenForRoot) {
    write_all(dir / "ro.png", {5});
    fs::permissions(dir / "ro.png", fs::perms(0444));
    EXPECT_EQ(error_of(dir / "ro.png"),
              (dir / "ro.png").string() + ": cannot write file (the file is read-only)");
    EXPECT_EQ(contents(dir / "ro.png"), std::vector<uint8_t>{5});
    EXPECT_EQ(names(), std::vector<std::string>{"ro.png"});
}

TEST_F(OutputFile, DirectorySocketAndBlockDeviceAreRefused) {
    EXPECT_EQ(error_of(dir), dir.string() + ": cannot write file (it is a directory)");
    int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::string socket_path = (dir / "s").string();
    ASSERT_LT(socket_path.size(), sizeof(address.sun_path));
    socket_path.copy(address.sun_path, socket_path.size());
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
    EXPECT_EQ(error_of(dir / "s"), socket_path + ": cannot write file (it is a socket)");
    ::close(fd);
    // A block device node of its own (root only), so no real disk is ever named.
    if (::mknod((dir / "b").c_str(), S_IFBLK | 0600, makedev(7, 200)) == 0) {
        EXPECT_EQ(error_of(dir / "b"), (dir / "b").string() +
                                           ": cannot write file (it is a block device; vkphong does not "
                                           "write images onto disks)");
        EXPECT_TRUE(fs::is_block_file(dir / "b"));
    } else {
        std::cout << "block device case skipped: mknod needs root (" << std::strerror(errno) << ")\n";
    }
}

TEST_F(OutputFile, DevNullTakesEverythingAndStaysADevice) {
    write_all("/dev/null");
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    struct stat status {};
    ASSERT_EQ(::stat("/dev/null", &status), 0);
    EXPECT_EQ(status.st_rdev, makedev(1, 3));
}

TEST_F(OutputFile, DevFullReportsNoSpace) {
    EXPECT_EQ(error_of("/dev/full"), "/dev/full: cannot write file (No space left on device)");
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST_F(OutputFile, FifoReaderGetsExactlyTheBytes) {
    ASSERT_EQ(::mkfifo((dir / "f").c_str(), 0600), 0);
    std::vector<uint8_t> read;
    std::thread reader([&] { read = contents(dir / "f"); }); // opens after the writer waits, or before
    write_all(dir / "f");
    reader.join();
    EXPECT_EQ(read, BYTES);
    EXPECT_TRUE(fs::is_fifo(dir / "f"));
    EXPECT_EQ(names(), std::vector<std::string>{"f"});
}

TEST_F(OutputFile, FifoWhoseReaderQuitsIsABrokenPipe) {
    ASSERT_EQ(::mkfifo((dir / "f").c_str(), 0600), 0);
    std::thread reader([&] {
        int fd = ::open((dir / "f").c_str(), O_RDONLY);
        char byte = 0;
        ASSERT_EQ(::read(fd, &byte, 1), 1); // the first byte, then the reader goes
        ::close(fd);
    });
    EXPECT_EQ(error_of(dir / "f"), (dir / "f").string() + ": cannot write file (Broken pipe)");
    reader.join();
}

// A full file system: a 64 KiB tmpfs where the test may mount one (root, mount namespace allowed).
TEST_F(OutputFile, FullFileSystemReportsNoSpaceAndLeavesNothing) {
    fs::create_directories(dir / "small");
    if (::mount("tmpfs", (dir / "small").c_str(), "tmpfs", 0, "size=64k") != 0) {
        GTEST_SKIP() << "cannot mount a small tmpfs (" << std::strerror(errno)
                     << "; needs root and mount rights); /dev/full covers ENOSPC";
    }
    std::string message = error_of(dir / "small" / "big.png");
    std::vector<std::string> left;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir / "small"))
        left.push_back(entry.path().filename().string());
    ::umount((dir / "small").c_str());
    EXPECT_EQ(message,
              (dir / "small" / "big.png").string() + ": cannot write file (No space left on device)");
    EXPECT_TRUE(left.empty());
}

} // namespace
