#include "core/skinning/delta_mush.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "core/skinning/packed_skin.hpp"
#include "core/weights/weld.hpp"

namespace marionette {

namespace {

// Welded vertices per thread below which waking another thread costs more than it saves.
constexpr std::size_t kVerticesPerTask = 4096;

Vec3 at(const std::vector<float>& p, std::uint32_t w) { return Vec3(p[4 * w], p[4 * w + 1], p[4 * w + 2]); }

void parallel(const SkinOptions& options, std::size_t count, const std::function<void(std::size_t, std::size_t)>& body) {
    ThreadPool& pool = options.pool ? *options.pool : ThreadPool::shared();
    const int threads = options.maxThreads > 0 ? std::min(options.maxThreads, pool.threadCount()) : pool.threadCount();
    if (threads <= 1 || count < 2 * kVerticesPerTask) return body(0, count);
    pool.parallelFor(count, std::max(kVerticesPerTask, (count + threads - 1) / threads), body);
}

}  // namespace

DeltaMush::DeltaMush(const Mesh& mesh, const DeltaMushOptions& options) : options_(options) {
    if (options_.iterations < 0) throw std::invalid_argument("delta mush: a negative number of iterations");
    if (!(options_.step > 0.0f && options_.step <= 1.0f)) throw std::invalid_argument("delta mush: the step must be in (0, 1]");
    const std::size_t n = mesh.positions.size();
    // Weld within a millionth of the mesh's size: seams, not nearby features.
    const Welding welding = weldVertices(mesh.positions, 1e-6f * std::max(boundsOf(mesh.positions).radius(), 1e-6f));
    welded_ = welding.welded;
    const std::size_t wn = welding.positions.size();
    representative_.assign(wn, 0);
    for (std::size_t v = n; v-- > 0;) representative_[welded_[v]] = static_cast<std::uint32_t>(v);

    // Adjacency and incident triangles over welded vertices.
    std::vector<std::vector<std::uint32_t>> adjacent(wn), fan(wn);
    for (const Triangle& t : mesh.triangles) {
        const std::array<std::uint32_t, 3> w{welded_[t[0]], welded_[t[1]], welded_[t[2]]};
        if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;  // collapsed by the weld
        const auto index = static_cast<std::uint32_t>(triangles_.size());
        triangles_.push_back(w);
        for (int k = 0; k < 3; ++k) {
            adjacent[w[k]].push_back(w[(k + 1) % 3]);
            adjacent[w[k]].push_back(w[(k + 2) % 3]);
            fan[w[k]].push_back(index);
        }
    }
    offsets_.assign(1, 0);
    fanOffsets_.assign(1, 0);
    for (std::size_t w = 0; w < wn; ++w) {
        auto& a = adjacent[w];
        std::sort(a.begin(), a.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
        neighbors_.insert(neighbors_.end(), a.begin(), a.end());
        offsets_.push_back(static_cast<std::uint32_t>(neighbors_.size()));
        fanTriangles_.insert(fanTriangles_.end(), fan[w].begin(), fan[w].end());
        fanOffsets_.push_back(static_cast<std::uint32_t>(fanTriangles_.size()));
    }

    // The smoothed rest mesh, its frames, and each vertex's delta and normal in them.
    std::vector<float> p(4 * wn, 0.0f), scratch;
    for (std::size_t w = 0; w < wn; ++w)
        for (int c = 0; c < 3; ++c) p[4 * w + c] = mesh.positions[representative_[w]][c];
    SkinOptions one;
    one.maxThreads = 1;
    smooth(p, scratch, one);
    restFrames_.resize(wn);
    for (std::size_t w = 0; w < wn; ++w) restFrames_[w] = frameAt(p, static_cast<std::uint32_t>(w));
    std::vector<Vec3> normals;
    vertexNormals(mesh.positions, mesh.triangles, normals);
    deltas_.resize(n);
    frameNormals_.resize(n);
    for (std::size_t v = 0; v < n; ++v) {
        const Frame& f = restFrames_[welded_[v]];
        const Vec3 d = mesh.positions[v] - at(p, welded_[v]);
        deltas_[v] = Vec3(f.tangent.dot(d), f.bitangent.dot(d), f.normal.dot(d));
        frameNormals_[v] = Vec3(f.tangent.dot(normals[v]), f.bitangent.dot(normals[v]), f.normal.dot(normals[v]));
    }
}

void DeltaMush::smooth(std::vector<float>& p, std::vector<float>& scratch, const SkinOptions& options) const {
    const std::size_t wn = offsets_.size() - 1;
    scratch.resize(p.size());
    const float step = options_.step;
    for (int it = 0; it < options_.iterations; ++it) {
        const float* in = p.data();
        float* out = scratch.data();
        parallel(options, wn, [&](std::size_t w0, std::size_t w1) {
            for (std::size_t w = w0; w < w1; ++w) {
                const std::uint32_t k0 = offsets_[w], k1 = offsets_[w + 1];
                float sx = 0, sy = 0, sz = 0;
                for (std::uint32_t k = k0; k < k1; ++k) {
                    const float* q = in + 4 * std::size_t(neighbors_[k]);
                    sx += q[0];
                    sy += q[1];
                    sz += q[2];
                }
                const float* self = in + 4 * w;
                float* o = out + 4 * w;
                if (k1 == k0) {
                    o[0] = self[0], o[1] = self[1], o[2] = self[2], o[3] = 0.0f;
                    continue;
                }
                const float t = step / static_cast<float>(k1 - k0);
                o[0] = self[0] + (t * sx - step * self[0]);
                o[1] = self[1] + (t * sy - step * self[1]);
                o[2] = self[2] + (t * sz - step * self[2]);
                o[3] = 0.0f;
            }
        });
        p.swap(scratch);
    }
}

DeltaMush::Frame DeltaMush::frameAt(const std::vector<float>& p, std::uint32_t w) const {
    Vec3 n = Vec3::Zero();
    for (std::uint32_t k = fanOffsets_[w]; k < fanOffsets_[w + 1]; ++k) {
        const auto& t = triangles_[fanTriangles_[k]];
        const Vec3 a = at(p, t[0]);
        n += (at(p, t[1]) - a).cross(at(p, t[2]) - a);
    }
    const float len = n.norm();
    Frame f;
    f.normal = len > 0.0f && std::isfinite(len) ? Vec3(n / len) : Vec3::UnitZ();
    Vec3 t = Vec3::Zero();
    if (offsets_[w + 1] > offsets_[w]) {
        const Vec3 edge = at(p, neighbors_[offsets_[w]]) - at(p, w);
        t = edge - f.normal.dot(edge) * f.normal;
        if (!(t.norm() > 1e-6f * edge.norm())) t = Vec3::Zero();
    }
    f.tangent = t.isZero() ? f.normal.unitOrthogonal() : Vec3(t.normalized());
    f.bitangent = f.normal.cross(f.tangent);
    return f;
}

void DeltaMush::apply(std::span<const Vec3> skinned, std::span<Vec3> positions, std::span<Vec3> normals,
                      std::span<const Vec3> restOffsets, const SkinOptions& options) const {
    const std::size_t n = welded_.size(), wn = offsets_.size() - 1;
    if (skinned.size() != n || positions.size() != n || (!normals.empty() && normals.size() != n) ||
        (!restOffsets.empty() && restOffsets.size() != n))
        throw std::invalid_argument("delta mush: spans of " + std::to_string(skinned.size()) + ", " +
                                    std::to_string(positions.size()) + ", " + std::to_string(normals.size()) + " and " +
                                    std::to_string(restOffsets.size()) + " for " + std::to_string(n) + " vertices");
    // Reused: no allocation per frame once warm. (Named through references: a lambda
    // running on a worker would otherwise see that thread's own thread_local copies.)
    thread_local std::vector<float> pBuffer, scratchBuffer;
    thread_local std::vector<Frame> frameBuffer;
    std::vector<float>& p = pBuffer;
    std::vector<float>& scratch = scratchBuffer;
    std::vector<Frame>& frames = frameBuffer;
    p.resize(4 * wn);
    for (std::size_t w = 0; w < wn; ++w) {
        const Vec3& s = skinned[representative_[w]];
        p[4 * w] = s.x(), p[4 * w + 1] = s.y(), p[4 * w + 2] = s.z(), p[4 * w + 3] = 0.0f;
    }
    smooth(p, scratch, options);
    frames.resize(wn);
    parallel(options, wn, [&](std::size_t w0, std::size_t w1) {
        for (std::size_t w = w0; w < w1; ++w) frames[w] = frameAt(p, static_cast<std::uint32_t>(w));
    });
    parallel(options, n, [&](std::size_t v0, std::size_t v1) {
        for (std::size_t v = v0; v < v1; ++v) {
            const std::uint32_t w = welded_[v];
            const Frame& f = frames[w];
            Vec3 d = deltas_[v];
            if (!restOffsets.empty()) {
                const Frame& r = restFrames_[w];
                const Vec3& o = restOffsets[v];
                d += Vec3(r.tangent.dot(o), r.bitangent.dot(o), r.normal.dot(o));
            }
            positions[v] = at(p, w) + d.x() * f.tangent + d.y() * f.bitangent + d.z() * f.normal;
            if (!normals.empty()) {
                const Vec3& m = frameNormals_[v];
                normals[v] = m.x() * f.tangent + m.y() * f.bitangent + m.z() * f.normal;
            }
        }
    });
}

std::shared_ptr<const DeltaMush> deltaMush(const Character& c) {
    return c.derived.get<DeltaMush>("delta mush", [&] { return std::make_shared<const DeltaMush>(c.mesh); });
}

}  // namespace marionette
