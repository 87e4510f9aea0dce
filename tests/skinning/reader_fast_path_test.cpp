// The readers' fast decimal path (text_scanner.cpp, made for the 10 ms Model1 load) gives
// exactly what std::from_chars gives, on the shapes of number the course files hold and on
// the edges of the path (15 digits, signs, a bare point), and leaves everything else to it.
#include <gtest/gtest.h>

#include <charconv>
#include <cstdio>
#include <random>
#include <string>

#include "core/io/course/attach_reader.hpp"
#include "core/io/obj/obj_reader.hpp"
#include "core/io/text_scanner.hpp"

using namespace marionette;

namespace {

float viaFromChars(const std::string& s) {
    double d = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), d);
    EXPECT_EQ(r.ptr, s.data() + s.size()) << s;
    return static_cast<float>(d);
}

void expectSameAsFromChars(const TextScanner& in, const std::string& s) {
    const float got = in.parseFloat(s, "value"), want = viaFromChars(s);
    ASSERT_EQ(std::signbit(got), std::signbit(want)) << s;
    ASSERT_EQ(got, want) << s;
}

void expectAttachError(const std::string& text, int joints, int vertices, int line, const std::string& needle) {
    try {
        parseAttach(text, "w.attach", joints, vertices);
        ADD_FAILURE() << "expected an error containing '" << needle << "'";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

}  // namespace

TEST(ReaderFastPath, MatchesFromCharsBitForBit) {
    const TextScanner in("", "test");
    std::mt19937_64 rng(11);
    for (int i = 0; i < 200000; ++i) {
        const int intDigits = static_cast<int>(rng() % 8), fracDigits = static_cast<int>(rng() % 10);
        std::string s = (rng() % 3 == 0) ? "-" : "";
        for (int k = 0; k < intDigits; ++k) s += static_cast<char>('0' + rng() % 10);
        if (intDigits == 0) s += '0';
        if (fracDigits > 0) {
            s += '.';
            for (int k = 0; k < fracDigits; ++k) s += static_cast<char>('0' + rng() % 10);
        }
        expectSameAsFromChars(in, s);
    }
    for (const char* s : {"0", "-0", "0.0602", "0.9398", "1", "-0.000001", "123456789012345", "0.123456789012345",
                          "-99999.9999999999", "1234567890123456", "0.1234567890123456", "3.4028234e38", "1e-7"})
        expectSameAsFromChars(in, s);
}

TEST(ReaderFastPath, LeavesErrorsToTheGeneralPath) {
    const TextScanner in("", "test.attach");
    for (const char* bad : {"-", ".", "1.2.3", "0x10", "1-", "--1", "nan", "1e40"})
        EXPECT_THROW(in.parseFloat(bad, "weight"), InputError) << bad;
}

TEST(ReaderFastPath, AttachRowsReadTheSameEitherWay) {
    // The same weights written plainly (the one-pass row reader) and in exponent form (which
    // only the general path reads) must give identical SkinWeights, blank and odd lines included.
    std::mt19937 rng(5);
    std::string plain, general;
    const int joints = 7, vertices = 3000;
    for (int v = 0; v < vertices; ++v) {
        if (v % 500 == 0) {
            plain += "\n";
            general += "   \t\n";
        }
        for (int c = 1; c < joints; ++c) {
            const int milli = rng() % 3 == 0 ? static_cast<int>(rng() % 1000) : 0;
            char a[32], b[32];
            std::snprintf(a, sizeof a, "%d.%03d", milli / 1000, milli % 1000);
            std::snprintf(b, sizeof b, "%de-3", milli);
            plain += a;
            general += b;
            plain += c + 1 < joints ? " " : (v % 3 ? "\r\n" : "\n");
            general += c + 1 < joints ? "\t" : " # comment\n";
        }
    }
    const SkinWeights p = parseAttach(plain, "plain.attach", joints, vertices);
    const SkinWeights g = parseAttach(general, "general.attach", joints, vertices);
    EXPECT_EQ(p.offsets, g.offsets);
    EXPECT_EQ(p.joints, g.joints);
    EXPECT_EQ(p.weights, g.weights);
    EXPECT_GT(p.joints.size(), 1000u);
}

TEST(ReaderFastPath, AttachErrorsStillNameTheLine) {
    expectAttachError("0 0.5\n0 0.5 0.1\n", 3, 2, 2, "3 weights, but a row holds 2");
    expectAttachError("0 0.5\n0 abc\n", 3, 2, 2, "is not a number");
    expectAttachError("0 0.5\n0 0.5\n0 1\n", 3, 2, 3, "more weight rows");
}

// Comments are found once for many lines (the next '#' of the text), yet every line still
// gets exactly its own: none before, none carried over, several on one line, none at the end.
TEST(ReaderFastPath, CommentsBelongToTheirOwnLines) {
    TextScanner in("a b\nc d # one\r\nplain\n#whole\n\nx#y#z\nlast", "t");
    const std::pair<std::string_view, std::string_view> want[] = {
        {"a b", ""}, {"c d ", "# one"}, {"plain", ""}, {"", "#whole"}, {"", ""}, {"x", "#y#z"}, {"last", ""}};
    for (const auto& [line, comment] : want) {
        ASSERT_TRUE(in.nextLine());
        EXPECT_EQ(in.line(), line) << in.lineNumber();
        EXPECT_EQ(in.comment(), comment) << in.lineNumber();
    }
    EXPECT_FALSE(in.nextLine());
    TextScanner end("1 2\n3 4 #", "t");
    ASSERT_TRUE(end.nextLine());
    EXPECT_EQ(end.comment(), "");
    ASSERT_TRUE(end.nextLine());
    EXPECT_EQ(end.line(), "3 4 ");
    EXPECT_EQ(end.comment(), "#");
}

// The .obj reader's one-pass "v x y z" and "f a b c" records (obj_reader.cpp) against the
// general path: the same mesh written plainly and in forms only the general path reads
// (exponents, "1//" corners) must give identical meshes, texture coordinates included.
TEST(ReaderFastPath, ObjRecordsReadTheSameEitherWay) {
    std::mt19937 rng(9);
    std::string plain, general;
    const int vertices = 2000;
    auto decimal = [&rng] {
        std::string s = rng() % 2 ? "-" : "";
        s += std::to_string(rng() % 1000);
        if (const int fraction = static_cast<int>(rng() % 8); fraction > 0) {
            s += '.';
            for (int k = 0; k < fraction; ++k) s += static_cast<char>('0' + rng() % 10);
        }
        return s;
    };
    for (int v = 0; v < vertices; ++v) {
        const std::string x = decimal(), y = decimal(), z = decimal();
        plain += "v " + x + "\t" + y + " " + z + (v % 3 ? "\r\n" : "\n");
        general += "v " + x + "e0 " + y + "e0 " + z + "e0\n";
    }
    plain += "vt 0 0\nvt 1 1\n";
    general += "vt 0 0\nvt 1 1\n";
    for (int t = 0; t < 3000; ++t) {
        const unsigned i = 1 + rng() % vertices, j = 1 + rng() % vertices, k = 1 + rng() % vertices;
        if (t == 1500) {  // texture coordinates from here on: later plain faces get "no uv" corners
            plain += "f " + std::to_string(i) + "/1 " + std::to_string(j) + "/2 " + std::to_string(k) + "/1\n";
            general += "f " + std::to_string(i) + "/1 " + std::to_string(j) + "/2 " + std::to_string(k) + "/1\n";
            continue;
        }
        plain += "f " + std::to_string(i) + " " + std::to_string(j) + "  " + std::to_string(k) + " \n";
        general += "f " + std::to_string(i) + "// " + std::to_string(j) + "// " + std::to_string(k) + "//\n";
    }
    const Mesh p = parseObj(plain, "plain.obj"), g = parseObj(general, "general.obj");
    ASSERT_EQ(p.positions.size(), std::size_t(vertices));
    ASSERT_EQ(p.positions.size(), g.positions.size());
    for (std::size_t v = 0; v < p.positions.size(); ++v) ASSERT_EQ(p.positions[v], g.positions[v]) << v;
    ASSERT_EQ(p.triangles.size(), 3000u);
    EXPECT_EQ(p.triangles, g.triangles);
    EXPECT_EQ(p.uvTriangles, g.uvTriangles);
    EXPECT_EQ(p.uvs.size(), g.uvs.size());
    EXPECT_FALSE(p.uvTriangles.empty());
}

TEST(ReaderFastPath, ObjErrorsStillNameTheLine) {
    auto expectObjError = [](const std::string& text, int line, const std::string& needle) {
        try {
            parseObj(text, "m.obj");
            ADD_FAILURE() << "expected an error containing '" << needle << "'";
        } catch (const InputError& e) {
            EXPECT_EQ(e.line(), line) << e.what();
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    const std::string three = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    expectObjError(three + "v 1 2\n", 4, "expected 'v x y z', got 2 numbers");
    expectObjError(three + "v 1 2 abc\n", 4, "'abc' is not a number");
    expectObjError(three + "f 1 2 0\n", 4, "vertex index 0 (OBJ indices start at 1)");
    expectObjError(three + "f 1 2 3\nf 1 2 7\nf 1 2 3\n", 5, "vertex index 7 out of range (the file has 3 vertices)");
    expectObjError(three + "f 1 2 99999999999\n", 4, "out of range");
    expectObjError(three + "f 1 2\n", 4, "a face needs at least 3 vertices, got 2");
    expectObjError(three + "f 1 2 x\n", 4, "is not an integer");
}
