#include "core/rig/uv_seams.hpp"

#include <unordered_map>

namespace marionette {

SplitMesh splitAtUvSeams(const Mesh& mesh) {
    SplitMesh out;
    if (mesh.uvTriangles.empty() || mesh.uvs.empty()) return out;
    const std::size_t n = mesh.positions.size();
    out.vertex.resize(n);
    out.uvs.assign(n, Vec2::Zero());
    for (std::size_t v = 0; v < n; ++v) out.vertex[v] = static_cast<std::uint32_t>(v);
    // Each vertex keeps the first coordinate it meets; later different ones make copies.
    std::vector<std::int64_t> firstUv(n, -1);
    std::unordered_map<std::uint64_t, std::uint32_t> copies;  // (vertex, uv index) -> split vertex
    out.triangles.resize(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = mesh.triangles[t][k], uv = mesh.uvTriangles[t][k];
            std::uint32_t split = v;
            if (firstUv[v] < 0) {
                firstUv[v] = uv;
                out.uvs[v] = mesh.uvs[uv];
            } else if (firstUv[v] != uv && mesh.uvs[std::size_t(firstUv[v])] != mesh.uvs[uv]) {
                const std::uint64_t key = (std::uint64_t(v) << 32) | uv;
                auto [it, added] = copies.emplace(key, static_cast<std::uint32_t>(out.vertex.size()));
                if (added) {
                    out.vertex.push_back(v);
                    out.uvs.push_back(mesh.uvs[uv]);
                }
                split = it->second;
            }
            out.triangles[t][k] = split;
        }
    return out;
}

}  // namespace marionette
