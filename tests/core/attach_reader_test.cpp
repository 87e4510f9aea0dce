#include "core/io/course/attach_reader.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/io/text_scanner.hpp"
#include "test_support.hpp"

using namespace marionette;

TEST(AttachReader, ColumnsAreJointsOneOnward) {
    const SkinWeights w = parseAttach("0 1 0 \n0.25 0 0.75\n", "a.attach", 4, 2);
    ASSERT_EQ(w.vertexCount(), 2);
    EXPECT_EQ(w.influenceCount(0), 1);
    EXPECT_EQ(w.joints[0], 2u);
    EXPECT_FLOAT_EQ(w.weight(1, 1), 0.25f);
    EXPECT_FLOAT_EQ(w.weight(1, 3), 0.75f);
    EXPECT_FLOAT_EQ(w.weight(1, 0), 0.0f);
}

TEST(AttachReader, NoFinalNewlineAndTrailingBlankLines) {
    EXPECT_EQ(parseAttach("1 0\n0 1", "a.attach", 3, 2).vertexCount(), 2);
    EXPECT_EQ(parseAttach("1 0\r\n0 1\r\n\r\n\n", "a.attach", 3, 2).vertexCount(), 2);
}

TEST(AttachReader, NormalizationMakesRowsSumToOne) {
    SkinWeights w = parseAttach("0.5 0.4996\n0 0\n", "a.attach", 3, 2);
    const NormalizeReport r = normalizeRows(w, 0);
    EXPECT_NEAR(w.rowSum(0), 1.0f, 1e-6f);
    EXPECT_NEAR(r.minSum, 0.0f, 1e-6f);
    EXPECT_NEAR(r.maxSum, 0.9996f, 1e-6f);
    // A row with no weight is bound to the fallback joint and reported.
    EXPECT_EQ(r.zeroRows, 1);
    EXPECT_EQ(r.firstZeroRow, 1);
    EXPECT_FLOAT_EQ(w.weight(1, 0), 1.0f);
}

TEST(AttachReader, BadInputNamesFileAndLine) {
    expectInputError([] { parseAttach("1 0\n1\n", "a.attach", 3, 2); }, 2,
                     "1 weight, but a row holds 2 (joints 1..2; file joint 0 has no column) for the 3 joints of the skeleton");
    expectInputError([] { parseAttach("1 0 0\n", "a.attach", 3, 1); }, 1, "3 weights, but the skeleton has 3 joints, so a row holds 2");
    expectInputError([] { parseAttach("1 x\n", "a.attach", 3, 1); }, 1, "not a number");
    expectInputError([] { parseAttach("1 inf\n", "a.attach", 3, 1); }, 1, "not finite");
    expectInputError([] { parseAttach("1 0\n0 1\n", "a.attach", 3, 1); }, 2, "more weight rows");
    expectInputError([] { parseAttach("1 0\n", "a.attach", 3, 2); }, 0, "1 weight row, but the mesh has 2 vertices, one row each");
    expectInputError([] { parseAttach("", "a.attach", 3, 2); }, 0, "0 weight rows");
}

// Weights paired with another character's skeleton or mesh: the message names both files and
// both counts, not just the .attach.
TEST(AttachReader, AMismatchNamesBothFilesAndBothCounts) {
    expectInputError([] { parseAttach("0.5 0.5\n0 1\n", "Other.attach", 4, 2, "Model.skel", "Model.obj"); }, 1,
                     "2 weights, but Model.skel has 4 joints, so a row holds 3 (joints 1..3; file joint 0 has no column): "
                     "are these weights for another skeleton?");
    expectInputError([] { parseAttach("0 1\n", "Other.attach", 3, 2, "Model.skel", "Model.obj"); }, 0,
                     "Other.attach: 1 weight row, but Model.obj has 2 vertices, one row each");
    expectInputError([] { parseAttach("0 1\n1 0\n", "Other.attach", 3, 1, "Model.skel", "Model.obj"); }, 2,
                     "more weight rows than the 1 vertices of Model.obj");
}

TEST(AttachReader, WriteThenReadGivesTheSameWeights) {
    SkinWeights w;
    w.addRow({{1, 0.125f}, {3, 0.875f}});
    w.addRow({{2, 1.0f}});
    const auto path = (std::filesystem::temp_directory_path() / "marionette_attach_rt.attach").string();
    writeAttach(path, w, 4);
    const SkinWeights back = readAttach(path, 4, 2);
    EXPECT_EQ(back.joints, w.joints);
    EXPECT_EQ(back.weights, w.weights);
    EXPECT_EQ(back.offsets, w.offsets);
    std::filesystem::remove(path);
}
