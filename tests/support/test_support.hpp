// What many tests share: the course models (loaded once per test binary), the skinning
// methods by id, and a check for `file:line: what` errors.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "core/io/asset_spec.hpp"
#include "core/skinning/skinning_method.hpp"

// Runs f, expects an InputError at `line` (0: whole file) whose message contains `needle`.
template <class F>
void expectInputError(F&& f, int line, const std::string& needle) {
    try {
        f();
        ADD_FAILURE() << "expected an InputError containing '" << needle << "'";
    } catch (const marionette::InputError& e) {
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

// The course models' folder: $MARIONETTE_COURSE_DATA, which CTest sets on every test (from
// CMake's MARIONETTE_COURSE_DATA, default data/course); data/course when a test binary is run
// by hand from the repository's root.
inline std::string courseDataDir() {
    const char* dir = std::getenv("MARIONETTE_COURSE_DATA");
    return dir && *dir ? dir : "data/course";
}

inline bool haveCourseData() {
    for (int n = 1; n <= 4; ++n)
        for (const char* ext : {".skel", ".obj", ".attach"})
            if (!std::filesystem::exists(courseDataDir() + "/Model" + std::to_string(n) + ext)) return false;
    return true;
}

inline std::string courseDataMissing() {
    return "the course models are not in " + courseDataDir() + " (see data/README.md; the course_data test says more)";
}

// First line of a test that reads the course models: without them it is skipped, and the one
// course_data test fails instead, saying where they should be.
#define SKIP_WITHOUT_COURSE_DATA()                                 \
    do {                                                           \
        if (!haveCourseData()) GTEST_SKIP() << courseDataMissing(); \
    } while (0)

// The prefix of course model n (1..4): $MARIONETTE_COURSE_DATA/ModelN. A test that forgot
// SKIP_WITHOUT_COURSE_DATA still fails with the reason, not with "cannot open file".
inline std::string courseModel(int n) {
    if (!haveCourseData()) throw std::runtime_error(courseDataMissing());
    return courseDataDir() + "/Model" + std::to_string(n);
}

// Course model n with normalized weights, read once and shared by every test that asks.
inline marionette::CharacterPtr loadCourseModel(int n) {
    static std::map<int, marionette::CharacterPtr> cache;
    auto& c = cache[n];
    if (!c) c = marionette::loadCharacter(marionette::AssetSpec::fromArgument(courseModel(n)));
    return c;
}

// A skinning method of the table by id ("lbs", "dqs", ...); fails the test if there is none.
inline const marionette::SkinningMethod& method(const char* id) {
    const marionette::SkinningMethod* m = marionette::findSkinningMethod(id);
    EXPECT_NE(m, nullptr) << id;
    return m ? *m : marionette::defaultSkinningMethod();
}

#include "core/skinning/fast_skinning.hpp"

// skinPacked into vectors it sizes: the kernels' tests compare whole outputs.
inline void skinVectors(const marionette::PackedSkin& packed, marionette::BlendKind blend,
                        std::span<const marionette::Affine> transforms, std::vector<marionette::Vec3>& positions,
                        std::vector<marionette::Vec3>* normals = nullptr, const marionette::SkinOptions& options = {}) {
    positions.resize(static_cast<std::size_t>(packed.vertexCount()));
    if (normals) normals->resize(positions.size());
    marionette::skinPacked(packed, blend, transforms, positions,
                           normals ? std::span<marionette::Vec3>(*normals) : std::span<marionette::Vec3>(), options);
}
