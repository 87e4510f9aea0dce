#include "core/weights/bone_heat.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <limits>
#include <numeric>

#include "core/weights/bone_segments.hpp"
#include "core/weights/cotangent_laplacian.hpp"
#include "core/weights/heat_sources.hpp"
#include "core/weights/occlusion_bvh.hpp"
#include "core/weights/weld.hpp"

namespace marionette {

namespace {

// Tolerances relative to the size of the scene (mesh and skeleton together).
constexpr float kWeldFraction = 1e-6f;
constexpr float kMinBoneDistanceFraction = 1e-4f;
constexpr double kDegenerateAreaFraction = 1e-14;

void report(const BoneHeatOptions& o, float fraction) {
    if (o.progress) o.progress(fraction);
}

std::string count(int n, const std::string& one, const std::string& many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

// Connected pieces of the welded surface, as the Laplacian couples them.
std::vector<int> componentsOf(const Eigen::SparseMatrix<double>& L) {
    std::vector<int> parent(L.rows());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    for (int col = 0; col < L.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(L, col); it; ++it)
            if (it.row() != col && it.value() > 0.0) parent[find(static_cast<int>(it.row()))] = find(col);
    std::vector<int> component(L.rows());
    for (int v = 0; v < L.rows(); ++v) component[v] = find(v);
    return component;
}

// Every vertex follows the root: what a skeleton without bones can do.
SkinWeights allToJoint(int vertexCount, std::uint32_t joint) {
    SkinWeights w;
    for (int v = 0; v < vertexCount; ++v) w.addRow({{joint, 1.0f}});
    return w;
}

// Removes the bones `joint` owns (none when joint < 0), counting them and the vertices that
// lie nearer to one of them than to any other bone, so the caller can say what was lost.
void leaveOutJoint(std::vector<BoneSegment>& bones, int joint, const std::vector<Vec3>& positions, BoneHeatResult& result) {
    if (joint < 0) return;
    const auto owned = [joint](const BoneSegment& b) { return b.owner == joint; };
    result.unweightedBones = static_cast<int>(std::count_if(bones.begin(), bones.end(), owned));
    if (result.unweightedBones == 0) return;
    for (const Vec3& p : positions) {
        float nearest = std::numeric_limits<float>::infinity();
        bool theirs = false;
        for (const BoneSegment& b : bones) {
            const float d = squaredDistanceToSegment(p, b.a, b.b);
            if (d < nearest) nearest = d, theirs = owned(b);
        }
        result.unweightedVertices += theirs;
    }
    bones.erase(std::remove_if(bones.begin(), bones.end(), owned), bones.end());
}

}  // namespace

BoneHeatResult computeBoneHeatWeights(const Skeleton& skeleton, const Mesh& mesh, const BoneHeatOptions& options) {
    BoneHeatResult result;
    const int n = mesh.vertexCount();
    if (skeleton.empty()) throw std::invalid_argument("bone heat needs a skeleton with at least one joint");
    const auto root = static_cast<std::uint32_t>(skeleton.root());

    std::vector<BoneSegment> bones = boneSegments(skeleton, options.leafBoneFraction);
    leaveOutJoint(bones, options.unweightedJoint, mesh.positions, result);
    if (bones.empty()) {
        result.weights = allToJoint(n, root);
        result.notes.push_back(result.unweightedBones > 0
                                   ? "every bone belongs to joint " + std::to_string(options.unweightedJoint) +
                                         ", which gets no weight: every vertex follows the root"
                                   : "the skeleton has no bone of nonzero length: every vertex follows the root");
        return result;
    }

    // Scale of the scene, for the tolerances.
    Bounds b = boundsOf(mesh.positions);
    for (const auto& bone : bones) {
        b.min = b.min.cwiseMin(bone.a).cwiseMin(bone.b);
        b.max = b.max.cwiseMax(bone.a).cwiseMax(bone.b);
    }
    const float diagonal = std::max((b.max - b.min).norm(), 1e-12f);

    // Weld duplicates, so seams do not cut the surface.
    const Welding weld = weldVertices(mesh.positions, kWeldFraction * diagonal);
    if (weld.duplicates() > 0)
        result.notes.push_back("welded " + count(weld.duplicates(), "duplicate vertex", "duplicate vertices") +
                               " (they get the same weights as the vertex they coincide with)");
    std::vector<Triangle> triangles(mesh.triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) triangles[t][k] = weld.welded[mesh.triangles[t][k]];
    const int m = static_cast<int>(weld.positions.size());

    const CotangentLaplacian lap = cotangentLaplacian(
        weld.positions, triangles, kDegenerateAreaFraction * static_cast<double>(diagonal) * diagonal);
    if (lap.degenerateTriangles > 0)
        result.notes.push_back("skipped " + count(lap.degenerateTriangles, "degenerate triangle", "degenerate triangles") +
                               " (repeated corners or no area)");
    report(options, 0.05f);

    // Heat sources: the nearest visible bone of every vertex.
    const OcclusionBvh bvh(weld.positions, triangles);
    const float minDistance = kMinBoneDistanceFraction * diagonal;
    std::vector<HeatSource> sources(m);
    int hidden = 0;
    for (int v = 0; v < m; ++v) {
        sources[v] = heatSourceAt(weld.positions[v], static_cast<std::uint32_t>(v), bones, &bvh, options.heatConstant,
                                  minDistance);
        hidden += sources[v].bones.empty();
        if (v % 4096 == 0) report(options, 0.05f + 0.25f * static_cast<float>(v) / m);
    }

    // A piece that no bone is visible from would get no heat at all (its system is singular):
    // heat it from its nearest bones, visible or not.
    const std::vector<int> component = componentsOf(lap.L);
    std::vector<char> heated(m, 0);
    for (int v = 0; v < m; ++v)
        if (!sources[v].bones.empty()) heated[component[v]] = 1;
    int blindPieces = 0, blindVertices = 0;
    std::vector<char> counted(m, 0);
    for (int v = 0; v < m; ++v) {
        if (heated[component[v]]) continue;
        sources[v] = heatSourceAt(weld.positions[v], static_cast<std::uint32_t>(v), bones, nullptr, options.heatConstant,
                                  minDistance);
        ++blindVertices;
        if (!counted[component[v]]) counted[component[v]] = 1, ++blindPieces;
    }
    hidden -= blindVertices;
    if (hidden > 0)
        result.notes.push_back(count(hidden, "vertex sees", "vertices see") + " no bone; their weights come by diffusion from their neighbors");
    if (blindPieces > 0)
        result.notes.push_back(count(blindPieces, "piece", "pieces") + " of the mesh (" + count(blindVertices, "vertex", "vertices") +
                               (blindPieces == 1 ? ") sees" : ") see") + " no bone at all; they are weighted by their nearest bones, ignoring visibility");

    // One column per joint that owns a bone.
    std::vector<int> columnOf(skeleton.size(), -1);
    std::vector<std::uint32_t> owners;
    for (const auto& bone : bones)
        if (columnOf[bone.owner] < 0) {
            columnOf[bone.owner] = static_cast<int>(owners.size());
            owners.push_back(static_cast<std::uint32_t>(bone.owner));
        }

    // (-L + A H) w = A H p. A vertex outside every triangle has no area and no Laplacian row;
    // any positive area gives it w = p.
    double meanArea = 0.0;
    for (double a : lap.vertexArea) meanArea += a;
    meanArea = meanArea > 0.0 ? meanArea / m : 1.0;
    std::vector<double> areaHeat(m);
    for (int v = 0; v < m; ++v)
        areaHeat[v] = (lap.vertexArea[v] > 0.0 ? lap.vertexArea[v] : meanArea) * sources[v].heat;
    Eigen::SparseMatrix<double> system = -lap.L;
    for (int v = 0; v < m; ++v) system.coeffRef(v, v) += areaHeat[v];
    system.makeCompressed();
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
    report(options, 0.4f);

    Eigen::MatrixXf heat(m, owners.size());  // heat(v, c): weight of owners[c] at welded vertex v
    if (solver.info() == Eigen::Success) {
        Eigen::VectorXd rhs(m);
        for (std::size_t c = 0; c < owners.size(); ++c) {
            rhs.setZero();
            for (int v = 0; v < m; ++v) {
                const auto& src = sources[v];
                for (auto bone : src.bones)
                    if (static_cast<std::size_t>(columnOf[bones[bone].owner]) == c)
                        rhs[v] += areaHeat[v] / static_cast<double>(src.bones.size());
            }
            heat.col(static_cast<Eigen::Index>(c)) = solver.solve(rhs).cast<float>();
            report(options, 0.4f + 0.6f * static_cast<float>(c + 1) / owners.size());
        }
    } else {
        // Not expected (every piece has heat, so the system is positive definite), but never
        // leave the user without weights: bind every vertex to its nearest bone.
        result.notes.push_back("the heat equation could not be solved; every vertex is bound rigidly to its nearest bone");
        heat.setZero();
        for (int v = 0; v < m; ++v)
            for (auto bone : sources[v].bones)
                heat(v, columnOf[bones[bone].owner]) += 1.0f / static_cast<float>(sources[v].bones.size());
    }

    // Rows: drop negligible weights, keep the largest few, renormalize.
    std::vector<std::pair<float, std::uint32_t>> ranked;
    std::vector<std::pair<std::uint32_t, float>> row;
    int unweighted = 0;
    result.weights.offsets.reserve(n + 1);
    for (int v = 0; v < n; ++v) {
        const auto wv = static_cast<Eigen::Index>(weld.welded[v]);
        ranked.clear();
        for (std::size_t c = 0; c < owners.size(); ++c) {
            const float w = heat(wv, static_cast<Eigen::Index>(c));
            if (w > 0.0f) ranked.emplace_back(w, owners[c]);
        }
        std::sort(ranked.begin(), ranked.end(), std::greater<>());
        row.clear();
        float sum = 0.0f;
        for (const auto& [w, joint] : ranked) {
            if (static_cast<int>(row.size()) >= std::max(options.maxInfluences, 1)) break;
            if (!row.empty() && w < options.minWeight) break;  // the largest one always stays
            row.emplace_back(joint, w);
            sum += w;
        }
        if (row.empty()) {
            ++unweighted;
            row.emplace_back(root, 1.0f);
            sum = 1.0f;
        }
        for (auto& e : row) e.second /= sum;
        result.weights.addRow(row);
    }
    if (unweighted > 0)
        result.notes.push_back(count(unweighted, "vertex", "vertices") + " received no heat; they follow the root rigidly");
    report(options, 1.0f);
    return result;
}

}  // namespace marionette
