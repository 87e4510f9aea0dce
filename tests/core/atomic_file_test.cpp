#include "core/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/io/text_scanner.hpp"

using namespace marionette;
namespace fs = std::filesystem;

TEST(AtomicFile, FailedWriteLeavesTheOldFileAndNoTemporary) {
    const fs::path dir = fs::temp_directory_path() / "marionette_atomic";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string target = (dir / "out.txt").string();
    writeFileAtomically(target, std::string("old"));
    EXPECT_THROW(writeFileAtomically(target,
                                     [](std::FILE* f) {
                                         std::fputs("half", f);
                                         throw std::runtime_error("disk on fire");
                                     }),
                 std::runtime_error);
    EXPECT_EQ(readTextFile(target), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
    fs::remove_all(dir);
}

TEST(AtomicFile, UnwritableDirectoryIsAClearError) {
    try {
        writeFileAtomically("/nonexistent-dir/out.obj", std::string("x"));
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/out.obj"), std::string::npos);
    }
}
