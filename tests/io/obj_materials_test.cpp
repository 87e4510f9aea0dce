// OBJ texture coordinates, material groups and .mtl libraries (Kd, map_Kd), through the
// course reader as a character's mesh and materials.
#include <gtest/gtest.h>

#include <fstream>

#include "core/io/image_file.hpp"
#include "core/io/obj/obj_materials.hpp"
#include "io_test_support.hpp"
#include "test_support.hpp"

using namespace marionette;

namespace {
void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

const char* kSquare =
    "mtllib square.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "usemtl red\nf 1/1 2/2 3/3\n"
    "usemtl picture\nf 1/1 3/3 4/4\n";
}  // namespace

TEST(ObjUvs, PerVertexWhenEveryFaceAgrees) {
    const ObjContents obj = parseObjContents(kSquare, "square.obj");
    ASSERT_EQ(obj.mesh.uvs.size(), 4u);
    EXPECT_TRUE(obj.mesh.uvTriangles.empty());
    EXPECT_TRUE(obj.mesh.uvs[2].isApprox(Vec2(1, 1)));
    ASSERT_EQ(obj.materialNames, (std::vector<std::string>{"red", "picture"}));
    ASSERT_EQ(obj.mesh.parts.size(), 2u);
    EXPECT_EQ(obj.mesh.parts[1].material, 1);
    EXPECT_EQ(obj.mesh.parts[1].firstTriangle, 1u);
    EXPECT_EQ(obj.libraries, (std::vector<std::string>{"square.mtl"}));
}

TEST(ObjUvs, PerCornerAcrossASeam) {
    // Vertex 1 and 3 get other coordinates in the second face: a seam down the diagonal.
    const Mesh m = parseObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
                            "f 1/1 2/2 3/3\nf 1/5 3/5 4/4\nf 2 3 4\n",
                            "seam.obj");
    ASSERT_EQ(m.uvTriangles.size(), 3u);
    EXPECT_EQ(m.uvTriangles[1], (Triangle{4, 4, 3}));
    // A face without coordinates gets (0, 0), appended to the pool.
    EXPECT_TRUE(m.uvs[m.uvTriangles[2][0]].isZero());
    Character c;
    c.skeleton = Skeleton::fromJoints({Joint{"root", -1, {}}});
    c.inverseBinds = inverseBindsFromRest(c.skeleton);
    c.mesh = m;
    for (int v = 0; v < 4; ++v) c.weights.addRow({{0u, 1.0f}});
    EXPECT_NO_THROW(validateCharacter(c, "seam.obj"));
}

TEST(ObjUvs, BadTextureCoordinatesNameTheLine) {
    expectInputError([] { parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n", "a.obj"); }, 5,
                     "texture coordinate index 2 out of range");
    expectInputError([] { parseObj("v 0 0 0\nvt 0 nan\n", "a.obj"); }, 2, "not finite");
    expectInputError([] { parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/-3 2 3\n", "a.obj"); }, 4, "reaches before the first");
}

TEST(ObjMaterials, KdAndMapKdThroughTheCourseReader) {
    iotest::ScratchDir dir;
    write(dir / "square.obj", kSquare);
    write(dir / "square.mtl", "# a library\nnewmtl red\nKd 1 0 0\n\nnewmtl picture\nKd 0.5 0.5 0.5\nmap_Kd -s 1 1 1 stripes.png\n");
    TextureImage stripes;
    stripes.width = 2;
    stripes.height = 1;
    stripes.rgba = {10, 20, 30, 255, 200, 210, 220, 255};
    const auto png = encodePng(stripes);
    std::ofstream(dir / "stripes.png", std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    write(dir / "square.skel", "0 0 0 -1\n0 1 0 0\n");
    write(dir / "square.attach", "1\n1\n1\n1\n");
    const CharacterPtr c = loadCharacter(AssetSpec::fromArgument(dir / "square"));
    ASSERT_EQ(c->materials.size(), 2u);
    EXPECT_EQ(c->materials[0].name, "red");
    EXPECT_TRUE(c->materials[0].baseColor.isApprox(Vec4(1, 0, 0, 1)));
    EXPECT_FALSE(c->materials[0].baseColorTexture);
    ASSERT_TRUE(c->materials[1].baseColorTexture);
    EXPECT_EQ(c->materials[1].baseColorTexture->rgba, stripes.rgba);
    EXPECT_TRUE(c->warnings.empty());
}

TEST(ObjMaterials, MissingOrBrokenLibrariesAreWarnings) {
    iotest::ScratchDir dir;
    write(dir / "square.obj", kSquare);
    ObjWithMaterials none = readObjWithMaterials(dir / "square.obj");
    ASSERT_EQ(none.warnings.size(), 1u);
    EXPECT_NE(none.warnings[0].find("square.mtl: cannot open file"), std::string::npos) << none.warnings[0];
    EXPECT_EQ(none.materials.size(), 2u);  // the names still make parts, drawn plain
    write(dir / "square.mtl", "newmtl red\nKd 1 zero 0\n");
    ObjWithMaterials broken = readObjWithMaterials(dir / "square.obj");
    ASSERT_FALSE(broken.warnings.empty());
    EXPECT_NE(broken.warnings[0].find("square.mtl:2: "), std::string::npos) << broken.warnings[0];
    write(dir / "square.mtl", "newmtl red\nKd 1 0 0\nnewmtl picture\nmap_Kd gone.png\n");
    ObjWithMaterials noImage = readObjWithMaterials(dir / "square.obj");
    ASSERT_EQ(noImage.warnings.size(), 1u);
    EXPECT_NE(noImage.warnings[0].find("gone.png"), std::string::npos);
    EXPECT_FALSE(noImage.materials[1].baseColorTexture);
}
