// The format registry: MODEL goes to one reader, chosen by extension or prefix, and the
// writers by the output's extension.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "core/io/format_registry.hpp"
#include "core/io/obj/obj_reader.hpp"
#include "test_support.hpp"

using namespace marionette;

TEST(AssetRegistry, EveryFormatHasAnIdADescriptionAndLowerCaseExtensions) {
    std::set<std::string> ids;
    for (const AssetFormat& f : assetFormats()) {
        EXPECT_TRUE(ids.insert(f.id).second) << f.id << " twice";
        EXPECT_GT(std::string(f.description).size(), 10u) << f.id;
        EXPECT_NE(f.read, nullptr) << f.id;
        for (const std::string& ext : f.extensions) {
            EXPECT_EQ(ext.front(), '.') << f.id;
            EXPECT_EQ(lowerExtension("x" + ext), ext) << f.id;
        }
    }
    EXPECT_TRUE(ids.count("course"));
    EXPECT_TRUE(ids.count("builtin"));
}

TEST(AssetRegistry, ExtensionsPrefixesAndNamesFindTheirReader) {
    SKIP_WITHOUT_COURSE_DATA();
    EXPECT_STREQ(findAssetFormat(AssetSpec::fromArgument(courseModel(1)))->id, "course");
    EXPECT_STREQ(findAssetFormat(AssetSpec::fromArgument(courseModel(1) + ".SKEL"))->id, "course");
    EXPECT_STREQ(findAssetFormat(AssetSpec::fromArgument("dog"))->id, "builtin");
    AssetSpec explicitFiles;
    explicitFiles.skel = courseModel(1) + ".skel";
    EXPECT_STREQ(findAssetFormat(explicitFiles)->id, "course");
    EXPECT_EQ(findAssetFormat(AssetSpec::fromArgument("/no/such/thing")), nullptr);
}

TEST(AssetRegistry, AMissingModelListsWhatCanBeOpened) {
    try {
        loadAsset(AssetSpec::fromArgument("/no/such/thing"));
        FAIL();
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("/no/such/thing"), std::string::npos) << what;
        for (const AssetFormat& f : assetFormats()) EXPECT_NE(what.find(f.description), std::string::npos) << what;
    }
}

TEST(AssetRegistry, SkinPicksACharacter) {
    const Asset a = loadAsset(AssetSpec::fromArgument("lamp"));
    AssetSpec spec = AssetSpec::fromArgument("lamp");
    EXPECT_EQ(pickCharacter(a, spec), a.characters[0]);
    spec.skin = 0;
    EXPECT_EQ(pickCharacter(a, spec), a.characters[0]);
    spec.skin = 1;
    try {
        pickCharacter(a, spec);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("has 1 skin (0)"), std::string::npos) << e.what();
    }
}

TEST(AssetRegistry, TheObjWriterWritesTheRestMesh) {
    const AssetWriter* w = findAssetWriter("out.OBJ");
    ASSERT_NE(w, nullptr);
    EXPECT_EQ(findAssetWriter("out.xyz"), nullptr);
    const Asset a = loadAsset(AssetSpec::fromArgument("humanoid"));
    const auto path = (std::filesystem::temp_directory_path() / "marionette_rest.obj").string();
    w->write(a, path, {});
    const Mesh back = readObj(path);
    EXPECT_EQ(back.vertexCount(), a.characters[0]->mesh.vertexCount());
    EXPECT_EQ(back.triangles, a.characters[0]->mesh.triangles);
    std::filesystem::remove(path);
}
