// Writes the tests' hand-made glTF files (test_gltf.hpp) into a folder, for the shell tests
// and the validator: write_test_gltf DIR
#include <cstdio>
#include <filesystem>

#include "test_gltf.hpp"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: write_test_gltf DIR\n");
        return 2;
    }
    const std::string dir = argv[1];
    std::filesystem::create_directories(dir);
    testgltf::richCharacter().write(dir, "rich.gltf");
    testgltf::richCharacter().write(dir, "rich.glb");
    testgltf::twoSkins().write(dir, "two-skins.gltf");
    testgltf::matrixNodes().write(dir, "matrix-nodes.gltf");
    testgltf::staticMesh().write(dir, "static-mesh.gltf");
    testgltf::sharedAccessors().write(dir, "shared-accessors.gltf");
    testgltf::texturedQuad().write(dir, "textured-quad.glb");
    return 0;
}
