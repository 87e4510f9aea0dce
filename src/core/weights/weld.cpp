#include "core/weights/weld.hpp"

#include <cmath>
#include <unordered_map>

namespace marionette {

namespace {

struct CellKey {
    std::int64_t x, y, z;
    bool operator==(const CellKey&) const = default;
};
struct CellHash {
    std::size_t operator()(const CellKey& k) const {
        return static_cast<std::size_t>(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
    }
};

}  // namespace

Welding weldVertices(const std::vector<Vec3>& positions, float tolerance) {
    Welding w;
    w.welded.resize(positions.size());
    // Cells as large as the tolerance: any match lies in the 27 cells around a vertex.
    const float cell = tolerance > 0.0f ? tolerance : 1.0f;
    std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> grid;
    grid.reserve(positions.size());
    const float tol2 = tolerance * tolerance;
    auto keyOf = [&](const Vec3& p) {
        return CellKey{static_cast<std::int64_t>(std::floor(p.x() / cell)), static_cast<std::int64_t>(std::floor(p.y() / cell)),
                       static_cast<std::int64_t>(std::floor(p.z() / cell))};
    };
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const Vec3& p = positions[v];
        const CellKey k = keyOf(p);
        std::int64_t match = -1;
        for (int dx = -1; dx <= 1 && match < 0; ++dx)
            for (int dy = -1; dy <= 1 && match < 0; ++dy)
                for (int dz = -1; dz <= 1 && match < 0; ++dz) {
                    const auto it = grid.find({k.x + dx, k.y + dy, k.z + dz});
                    if (it == grid.end()) continue;
                    for (std::uint32_t u : it->second)
                        if ((w.positions[u] - p).squaredNorm() <= tol2) {
                            match = u;
                            break;
                        }
                }
        if (match >= 0) {
            w.welded[v] = static_cast<std::uint32_t>(match);
        } else {
            const auto id = static_cast<std::uint32_t>(w.positions.size());
            w.positions.push_back(p);
            grid[k].push_back(id);
            w.welded[v] = id;
        }
    }
    return w;
}

}  // namespace marionette
