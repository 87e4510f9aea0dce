// FileText: a regular file's bytes through a mapping, everything else (and every error)
// exactly as readTextFile gives it.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "core/io/file_text.hpp"
#include "core/io/text_scanner.hpp"

using namespace marionette;

namespace {

std::string errorOf(auto&& read) {
    try {
        read();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(FileText, GivesARegularFilesBytes) {
    const std::string path = (std::filesystem::temp_directory_path() / "marionette_file_text_test.txt").string();
    const std::string bytes = std::string("v 1 2 3\r\n# a comment\n", 22) + std::string(1, '\0') + "f 1 1 1";
    std::ofstream(path, std::ios::binary) << bytes;
    {
        const FileText file(path);
        EXPECT_EQ(file.text(), bytes);
        EXPECT_EQ(file.text(), readTextFile(path));
    }
    std::ofstream(path, std::ios::binary | std::ios::trunc).flush();  // empty: no mapping, no bytes
    EXPECT_TRUE(FileText(path).text().empty());
    std::filesystem::remove(path);
}

TEST(FileText, ErrorsAreReadTextFiles) {
    const std::string missing = (std::filesystem::temp_directory_path() / "marionette_no_such_file.obj").string();
    const std::string dir = std::filesystem::temp_directory_path().string();
    EXPECT_EQ(errorOf([&] { FileText f(missing); }), errorOf([&] { readTextFile(missing); }));
    EXPECT_EQ(errorOf([&] { FileText f(dir); }), errorOf([&] { readTextFile(dir); }));
    EXPECT_NE(errorOf([&] { FileText f(dir); }), "(no error)");
}
