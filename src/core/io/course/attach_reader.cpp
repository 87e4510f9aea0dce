#include "core/io/course/attach_reader.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "core/io/atomic_file.hpp"
#include "core/io/file_text.hpp"
#include "core/io/simple_decimal.hpp"
#include "core/io/text_scanner.hpp"

namespace marionette {

namespace {

std::string counted(std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

// The common row, exactly `columns` plain decimals, in one pass without splitting it into
// fields first: appends its nonzero weights (their joints ascend, as SkinWeights wants)
// and returns true. Returns false, having appended nothing, for anything else (a blank
// line, a wrong count, any other number form), which the general path then reads or reports.
bool appendPlainRow(std::string_view line, int columns, SkinWeights& w) {
    const std::size_t mark = w.joints.size();
    int column = 0;
    const char* p = line.data();
    const char* const end = p + line.size();
    for (;;) {
        while (p != end && isFieldSeparator(*p)) ++p;
        if (p == end) break;
        double value;
        // Most columns of a course file are a lone "0": skip them without converting.
        if (column != columns && *p == '0' && (p + 1 == end || isFieldSeparator(p[1]))) {
            ++p;
            ++column;
            continue;
        }
        const char* next = column == columns ? nullptr : scanSimpleDecimal(p, end, value);
        if (!next) {
            w.joints.resize(mark);
            w.weights.resize(mark);
            return false;
        }
        p = next;
        if (static_cast<float>(value) != 0.0f) {
            w.joints.push_back(static_cast<std::uint32_t>(column + 1));
            w.weights.push_back(static_cast<float>(value));
        }
        ++column;
    }
    if (column != columns || column == 0) {
        w.joints.resize(mark);
        w.weights.resize(mark);
        return false;
    }
    w.offsets.push_back(static_cast<std::uint32_t>(w.joints.size()));
    return true;
}

}  // namespace

SkinWeights parseAttach(std::string_view text, const std::string& source, int jointCount, int vertexCount,
                        const std::string& skeletonSource, const std::string& meshSource) {
    const std::string skeleton = skeletonSource.empty() ? "the skeleton" : skeletonSource;
    const std::string mesh = meshSource.empty() ? "the mesh" : meshSource;
    TextScanner in(text, source);
    const int columns = jointCount - 1;
    SkinWeights w;
    w.offsets.reserve(vertexCount + 1);
    // Room for every nonzero weight at once, so the arrays never move while they grow: a row
    // holds at most `columns`, and each takes two characters at least ("1 "). Pages of the
    // room left over are never touched, so they cost no memory.
    const std::size_t most = std::min(static_cast<std::size_t>(std::max(vertexCount, 0)) * static_cast<std::size_t>(std::max(columns, 0)),
                                      text.size() / 2 + 1);
    w.joints.reserve(most);
    w.weights.reserve(most);
    std::vector<std::pair<std::uint32_t, float>> row;
    int rows = 0;
    while (in.nextLine()) {
        if (rows < vertexCount && appendPlainRow(in.line(), columns, w)) {
            ++rows;
            continue;
        }
        const auto& f = in.fields();
        if (f.empty()) continue;  // blank (trailing) lines
        if (static_cast<int>(f.size()) != columns) {
            const std::string holds = std::to_string(columns) + " (joints 1.." + std::to_string(jointCount - 1) +
                                      "; file joint 0 has no column)";
            // A first row that does not fit is a whole file made for another skeleton, most likely.
            if (rows == 0)
                in.fail(counted(f.size(), "weight", "weights") + ", but " + skeleton + " has " + std::to_string(jointCount) +
                        " joints, so a row holds " + holds + ": are these weights for another skeleton?");
            in.fail(counted(f.size(), "weight", "weights") + ", but a row holds " + holds + " for the " +
                    std::to_string(jointCount) + " joints of " + skeleton);
        }
        if (rows == vertexCount)
            in.fail("more weight rows than the " + std::to_string(vertexCount) + " vertices of " + mesh);
        row.clear();
        for (int c = 0; c < columns; ++c) {
            const float value = in.parseFloat(f[c], "weight");
            if (value != 0.0f) row.emplace_back(static_cast<std::uint32_t>(c + 1), value);
        }
        w.addRow(row);
        ++rows;
    }
    // A one-joint skeleton has no columns: every vertex follows the root.
    if (columns == 0) {
        row.clear();
        while (rows < vertexCount) {
            w.addRow(row);
            ++rows;
        }
    }
    if (rows != vertexCount)
        throw InputError(source, 0,
                         counted(rows, "weight row", "weight rows") + ", but " + mesh + " has " + std::to_string(vertexCount) +
                             " vertices, one row each");
    return w;
}

SkinWeights readAttach(const std::string& path, int jointCount, int vertexCount, const std::string& skeletonSource,
                       const std::string& meshSource) {
    const FileText file(path);
    return parseAttach(file.text(), path, jointCount, vertexCount, skeletonSource, meshSource);
}

void writeAttach(const std::string& path, const SkinWeights& weights, int jointCount) {
    writeFileAtomically(path, [&](std::FILE* out) {
        std::vector<float> row(jointCount, 0.0f);
        for (int v = 0; v < weights.vertexCount(); ++v) {
            std::fill(row.begin(), row.end(), 0.0f);
            for (auto i = weights.offsets[v]; i < weights.offsets[v + 1]; ++i) row[weights.joints[i]] = weights.weights[i];
            for (int j = 1; j < jointCount; ++j) {
                if (row[j] == 0.0f) std::fputs(j + 1 < jointCount ? "0 " : "0", out);
                else std::fprintf(out, j + 1 < jointCount ? "%.9g " : "%.9g", row[j]);
            }
            std::fputc('\n', out);
        }
    });
}

}  // namespace marionette
