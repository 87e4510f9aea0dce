// The handles file (VERTEX X Y Z) and the freeze file (vertex indices) of `marionette meshik`.
#include <gtest/gtest.h>

#include "core/meshik/handles_file.hpp"
#include "test_support.hpp"

using namespace marionette;
using namespace marionette::meshik;

TEST(HandlesFile, ReadsHandlesWithCommentsBlankLinesAndCrlf) {
    const auto h = parseHandles("# drag the hand\r\n\r\n12 0.5 -1 2e-1  # the hand\r\n  0\t1 2 3\n", "h.txt", 20);
    ASSERT_EQ(h.size(), 2u);
    EXPECT_EQ(h[0].vertex, 12);
    EXPECT_EQ(h[0].target, Vec3(0.5f, -1.0f, 0.2f));
    EXPECT_EQ(h[0].line, 3);
    EXPECT_EQ(h[1].vertex, 0);
    EXPECT_EQ(h[1].target, Vec3(1, 2, 3));
    EXPECT_EQ(h[1].line, 4);
}

TEST(HandlesFile, BadLinesNameTheirLine) {
    expectInputError([] { parseHandles("1 0 0 0\n2 0 0\n", "h.txt", 10); }, 2, "expected 'VERTEX X Y Z'");
    expectInputError([] { parseHandles("1 0 0 0 4\n", "h.txt", 10); }, 1, "got 5 fields");
    expectInputError([] { parseHandles("1.5 0 0 0\n", "h.txt", 10); }, 1, "is not an integer");
    expectInputError([] { parseHandles("\n-1 0 0 0\n", "h.txt", 10); }, 2, "not a vertex of the mesh, which has 10");
    expectInputError([] { parseHandles("10 0 0 0\n", "h.txt", 10); }, 1, "0..9");
    expectInputError([] { parseHandles("99999999999999999999 0 0 0\n", "h.txt", 10); }, 1, "out of range");
    expectInputError([] { parseHandles("1 0 nan 0\n", "h.txt", 10); }, 1, "Y");
    expectInputError([] { parseHandles("1 0 0 1e39\n", "h.txt", 10); }, 1, "Z");
    expectInputError([] { parseHandles("3 0 0 0\n# again\n3 1 1 1\n", "h.txt", 10); }, 3,
                     "vertex 3 already has a handle (line 1)");
}

TEST(HandlesFile, AFileWithNoHandleIsAnError) {
    expectInputError([] { parseHandles("# nothing yet\n\n", "h.txt", 10); }, 0, "no handles");
    expectInputError([] { parseHandles("", "h.txt", 10); }, 0, "no handles");
}

TEST(HandlesFile, FormatReadsBackExactly) {
    const std::vector<HandleLine> h = {{7, Vec3(0.1f, -2.5e-7f, 3.0f), 0}, {0, Vec3(1.0f / 3.0f, 1e30f, -0.0f), 0}};
    const auto back = parseHandles(formatHandles(h), "written.txt", 8);
    ASSERT_EQ(back.size(), 2u);
    for (std::size_t i = 0; i < h.size(); ++i) {
        EXPECT_EQ(back[i].vertex, h[i].vertex);
        EXPECT_EQ(back[i].target, h[i].target);
    }
}

TEST(FreezeFile, ReadsIndicesAnyNumberALine) {
    const auto v = parseVertexList("# the body\n1 2 3\n\n 4\t5 # and the head\n4\n", "f.txt", 6);
    ASSERT_EQ(v.size(), 6u);
    EXPECT_EQ(v[0].vertex, 1);
    EXPECT_EQ(v[3].vertex, 4);
    EXPECT_EQ(v[3].line, 4);
    EXPECT_EQ(v[5].line, 5);  // duplicates are kept, each with its line
    EXPECT_TRUE(parseVertexList("# none\n", "f.txt", 6).empty());
}

TEST(FreezeFile, BadIndicesNameTheirLine) {
    expectInputError([] { parseVertexList("1 2\n3 x\n", "f.txt", 6); }, 2, "'x' is not an integer");
    expectInputError([] { parseVertexList("1 2 6\n", "f.txt", 6); }, 1, "not a vertex of the mesh, which has 6");
    expectInputError([] { parseVertexList("1,2\n", "f.txt", 6); }, 1, "is not an integer");
}

TEST(FreezeFile, AMissingFileIsAnError) {
    expectInputError([] { readVertexList("/nonexistent/f.txt", 6); }, 0, "cannot open");
    expectInputError([] { readHandles("/nonexistent/h.txt", 6); }, 0, "cannot open");
}
