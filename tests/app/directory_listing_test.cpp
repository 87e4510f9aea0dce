#include "app/directory_listing.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace marionette::app {
namespace {

namespace fs = std::filesystem;

TEST(DirectoryListing, FoldersFirstThenMatchingFilesByName) {
    const fs::path dir = fs::temp_directory_path() / ("listing_test_" + std::to_string(::getpid()));
    fs::create_directories(dir / "zoo");
    fs::create_directories(dir / "animals");
    fs::create_directories(dir / ".hidden_dir");
    for (const char* f : {"b.skel", "A.SKEL", "a.obj", ".c.skel", "notes.txt"}) std::ofstream(dir / f) << "x";

    const DirectoryListing l = listDirectory(dir.string(), {".skel"});
    EXPECT_TRUE(l.error.empty()) << l.error;
    ASSERT_EQ(l.entries.size(), 4u);
    EXPECT_EQ(l.entries[0].name, "animals");
    EXPECT_TRUE(l.entries[0].isDirectory);
    EXPECT_EQ(l.entries[1].name, "zoo");
    EXPECT_EQ(l.entries[2].name, "A.SKEL");
    EXPECT_FALSE(l.entries[2].isDirectory);
    EXPECT_EQ(l.entries[3].name, "b.skel");

    EXPECT_EQ(listDirectory(dir.string(), {}).entries.size(), 6u);  // every file, still no hidden ones
    fs::remove_all(dir);
}

TEST(DirectoryListing, AMissingDirectoryIsAnErrorNotAThrow) {
    const DirectoryListing l = listDirectory("/no/such/directory/here", {});
    EXPECT_FALSE(l.error.empty());
    EXPECT_NE(l.error.find("/no/such/directory/here"), std::string::npos) << l.error;
    EXPECT_TRUE(l.entries.empty());
}

TEST(DirectoryListing, ExtensionsIgnoreCase) {
    EXPECT_TRUE(hasExtension("shot.PNG", {".png", ".jpg"}));
    EXPECT_TRUE(hasExtension("dir.d/shot.jpg", {".png", ".jpg"}));
    EXPECT_FALSE(hasExtension("shot.gif", {".png", ".jpg"}));
    EXPECT_FALSE(hasExtension("png", {".png"}));
    EXPECT_TRUE(hasExtension("anything", {}));
}

}  // namespace
}  // namespace marionette::app
