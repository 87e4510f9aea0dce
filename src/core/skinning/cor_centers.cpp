#include "core/skinning/cor_centers.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "core/skinning/kernels/kernel_args.hpp"
#include "core/skinning/packed_skin.hpp"

namespace marionette {

namespace {

using Row = std::vector<std::pair<std::uint32_t, float>>;  // (joint, weight), joints increasing

// A sparse row as bytes, for hashing rows and finding identical ones.
std::string rowKey(const Row& row) {
    std::string key(row.size() * 8, '\0');
    std::memcpy(key.data(), row.data(), key.size());
    return key;
}

Row weightRow(const SkinWeights& w, std::uint32_t v) {
    Row row;
    for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i)
        if (w.weights[i] > 0.0f) row.emplace_back(w.joints[i], w.weights[i]);
    return row;
}

// The mean of three rows (joints increasing in each), weights summed and divided by 3.
Row meanRow(const Row& a, const Row& b, const Row& c) {
    Row out;
    out.reserve(a.size() + b.size() + c.size());
    for (const Row* r : {&a, &b, &c}) out.insert(out.end(), r->begin(), r->end());
    std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    Row merged;
    for (const auto& [j, w] : out) {
        if (!merged.empty() && merged.back().first == j) merged.back().second += w;
        else merged.emplace_back(j, w);
    }
    for (auto& e : merged) e.second /= 3.0f;
    return merged;
}

// exp(-t) for t >= 0, in plain arithmetic the compiler vectorizes: 2^(-t log2 e) split into
// an integer power (built in the exponent bits) and a fraction in [-0.5, 0.5] (a degree-6
// Taylor polynomial, relative error about 2e-7). Beyond t = 60 (e^-60 = 1e-26) the result
// is exactly 0, so that no product with it becomes a denormal, which costs a hundred cycles.
inline float expNegative(float t) {
    const float clamped = std::min(t, 60.0f);
    const float z = -clamped * 1.44269504f;
    const int i = static_cast<int>(z - 0.5f);  // z <= 0: rounds to nearest
    const float f = (z - static_cast<float>(i)) * 0.69314718f;
    const float p =
        1.0f + f * (1.0f + f * (0.5f + f * (1.0f / 6 + f * (1.0f / 24 + f * (1.0f / 120 + f * (1.0f / 720))))));
    const float e = p * std::bit_cast<float>((i + 127) << 23);
    return e * static_cast<float>(t < 60.0f);  // a multiply, not a branch: it vectorizes
}

// sumPair's vector width: 16 floats, one AVX-512 register (two AVX2, four SSE).
constexpr int kPairLanes = 16;

// One joint pair's triangle entries (structure of arrays over all pairs, pair by pair).
struct PairEntries {
    std::vector<std::uint64_t> keys;      // pair key j * joints + k (j < k), sorted
    std::vector<std::uint32_t> offsets;   // entries of keys[p]: [offsets[p], offsets[p + 1])
    std::vector<float> a, b, abA, cx, cy, cz;  // w_tj, w_tk, w_tj w_tk A_t, and that times the centroid
    std::vector<double> bound;                 // per pair: sum of abA, the most its entries can add up to

    // Entries of the pair (j, k), or an empty range.
    // The index of pair `key`, or -1.
    std::ptrdiff_t find(std::uint64_t key) const {
        const auto it = std::lower_bound(keys.begin(), keys.end(), key);
        return it == keys.end() || *it != key ? -1 : it - keys.begin();
    }
};

// Triangles merged by identical mean weights: summed area and area-weighted centroid.
struct TriangleCluster {
    Row weights;
    double area = 0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // sum of A_t c_t
};

PairEntries buildPairEntries(const Mesh& mesh, const SkinWeights& w, std::uint64_t joints, std::uint32_t bins,
                             double& totalArea) {
    std::vector<Row> rows(w.vertexCount());
    for (int v = 0; v < w.vertexCount(); ++v) rows[v] = weightRow(w, static_cast<std::uint32_t>(v));
    std::unordered_map<std::string, std::size_t> clusterOf;
    std::vector<TriangleCluster> clusters;
    totalArea = 0;
    for (const auto& [ia, ib, ic] : mesh.triangles) {
        const Eigen::Vector3d pa = mesh.positions[ia].cast<double>(), pb = mesh.positions[ib].cast<double>(),
                              pc = mesh.positions[ic].cast<double>();
        const double area = 0.5 * (pb - pa).cross(pc - pa).norm();
        if (!(area > 0)) continue;
        totalArea += area;
        Row mean = meanRow(rows[ia], rows[ib], rows[ic]);
        if (mean.size() < 2) continue;  // one joint: similar to nobody (s needs a pair)
        const auto [it, added] = clusterOf.try_emplace(rowKey(mean), clusters.size());
        if (added) clusters.push_back({std::move(mean)});
        TriangleCluster& cl = clusters[it->second];
        cl.area += area;
        cl.moment += area * (pa + pb + pc) / 3.0;
    }

    // One entry per pair of joints of each cluster; with `bins`, entries of one pair whose
    // weights fall in the same cell of a bins x bins grid are merged into one at their
    // abA-weighted mean weights (the Gaussian is smooth on the scale of sigma, so the
    // merged sum errs only to second order in the cell's size).
    struct Entry {
        std::uint64_t key;  // the pair (j * joints + k), then the cell
        double a, b, abA;   // abA-weighted sums of the weights, and abA's sum
        Eigen::Vector3d moment;  // abA times the centroid, summed
    };
    const std::uint64_t cells = std::uint64_t(bins) * bins;
    std::vector<Entry> entries;
    std::unordered_map<std::uint64_t, std::uint32_t> entryOf;  // (pair, cell) -> entry, with bins
    for (const TriangleCluster& cl : clusters)
        for (std::size_t x = 0; x < cl.weights.size(); ++x)
            for (std::size_t y = x + 1; y < cl.weights.size(); ++y) {
                const auto [j, a] = cl.weights[x];
                const auto [k, b] = cl.weights[y];
                const double abA = double(a) * b * cl.area;
                const Entry e{j * joints + k, abA * a, abA * b, abA, abA * cl.moment / cl.area};
                if (bins == 0) {
                    entries.push_back(e);
                    continue;
                }
                auto cellOf = [&](float v) { return std::min<std::uint64_t>(std::uint64_t(v * bins), bins - 1); };
                const std::uint64_t key = e.key * cells + cellOf(a) * bins + cellOf(b);
                const auto [it, added] = entryOf.try_emplace(key, static_cast<std::uint32_t>(entries.size()));
                if (added) {
                    entries.push_back(e);
                    entries.back().key = key;
                } else {
                    Entry& m = entries[it->second];
                    m.a += e.a, m.b += e.b, m.abA += e.abA, m.moment += e.moment;
                }
            }
    if (bins > 0)
        for (Entry& e : entries) e.key /= cells;  // back to the pair alone
    std::stable_sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) { return x.key < y.key; });

    // Each pair's entries start at a multiple of kPairLanes and are padded with zeros (abA
    // = 0: they add nothing) to one, so that sumPair runs whole vectors only, a loop the
    // compiler turns into the vector body alone. (An `omp simd` loop over the bare range
    // left much scalar work around its body: loads and lane inserts were the hot spots of
    // its profile, and Model1's precomputation took 3x the time.)
    PairEntries out;
    const std::size_t n = entries.size();
    std::size_t padded = 0;
    for (std::size_t e = 0; e < n; ++e) {
        if (e == 0 || entries[e].key != entries[e - 1].key) padded = (padded + kPairLanes - 1) / kPairLanes * kPairLanes;
        ++padded;
    }
    padded = (padded + kPairLanes - 1) / kPairLanes * kPairLanes;
    for (auto* v : {&out.a, &out.b, &out.abA, &out.cx, &out.cy, &out.cz}) v->assign(padded, 0.0f);
    std::size_t at = 0;
    for (std::size_t e = 0; e < n; ++e) {
        const Entry& en = entries[e];
        if (e == 0 || en.key != entries[e - 1].key) {
            at = (at + kPairLanes - 1) / kPairLanes * kPairLanes;
            out.keys.push_back(en.key);
            out.offsets.push_back(static_cast<std::uint32_t>(at));
        }
        out.a[at] = float(en.a / en.abA);  // the abA-weighted means (a single entry's own weights)
        out.b[at] = float(en.b / en.abA);
        out.abA[at] = float(en.abA);
        out.cx[at] = float(en.moment.x());
        out.cy[at] = float(en.moment.y());
        out.cz[at] = float(en.moment.z());
        ++at;
    }
    out.offsets.push_back(static_cast<std::uint32_t>((at + kPairLanes - 1) / kPairLanes * kPairLanes));
    out.bound.assign(out.keys.size(), 0.0);
    for (std::size_t p = 0; p < out.keys.size(); ++p)
        for (std::uint32_t e = out.offsets[p]; e < out.offsets[p + 1]; ++e) out.bound[p] += out.abA[e];
    return out;
}

// sum over one pair's entries of g * (abA, abA c), g = exp(-(x b - y a)^2 / sigma^2).
// Nearly all of the precomputation's time is here, so it is compiled three times: for
// AVX-512, for AVX2 + FMA and for the x86-64 baseline, and the best the CPU runs is used.
// (A function with its own target may inline this baseline code; nothing of the wider
// instruction sets leaks out.)
struct PairSums {
    float den = 0, x = 0, y = 0, z = 0;
};
__attribute__((always_inline)) inline PairSums sumPair(const PairEntries& pe, std::uint32_t e0, std::uint32_t e1,
                                                        float x, float y, float invSigma2) {
    // [e0, e1) is whole groups of kPairLanes (buildPairEntries pads it): one accumulator
    // per lane, summed once at the end.
    float d[kPairLanes] = {}, sx[kPairLanes] = {}, sy[kPairLanes] = {}, sz[kPairLanes] = {};
    for (std::uint32_t e = e0; e < e1; e += kPairLanes) {
        const float* a = pe.a.data() + e;
        const float* b = pe.b.data() + e;
        const float* abA = pe.abA.data() + e;
        const float* cx = pe.cx.data() + e;
        const float* cy = pe.cy.data() + e;
        const float* cz = pe.cz.data() + e;
        for (int l = 0; l < kPairLanes; ++l) {
            const float u = x * b[l] - y * a[l];
            const float g = expNegative(u * u * invSigma2);
            d[l] += g * abA[l];
            sx[l] += g * cx[l];
            sy[l] += g * cy[l];
            sz[l] += g * cz[l];
        }
    }
    PairSums s;
    for (int l = 0; l < kPairLanes; ++l) s.den += d[l], s.x += sx[l], s.y += sy[l], s.z += sz[l];
    return s;
}

using SumPair = PairSums (*)(const PairEntries&, std::uint32_t, std::uint32_t, float, float, float);
__attribute__((target("arch=x86-64-v4"))) PairSums sumPairAvx512(const PairEntries& pe, std::uint32_t e0,
                                                                  std::uint32_t e1, float x, float y, float s) {
    return sumPair(pe, e0, e1, x, y, s);
}
__attribute__((target("arch=x86-64-v3"))) PairSums sumPairAvx2(const PairEntries& pe, std::uint32_t e0,
                                                                std::uint32_t e1, float x, float y, float s) {
    return sumPair(pe, e0, e1, x, y, s);
}
PairSums sumPairBaseline(const PairEntries& pe, std::uint32_t e0, std::uint32_t e1, float x, float y, float s) {
    return sumPair(pe, e0, e1, x, y, s);
}
SumPair bestSumPair() {
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512dq"))
        return sumPairAvx512;
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return sumPairAvx2;
    return sumPairBaseline;
}

// One of a row's joint pairs: its weights, their product, and the most it can add.
struct PairTerm {
    double most, xy;
    float x, y;
    std::ptrdiff_t pair;
};

// Pairs that together could add less than this fraction of the denominator are skipped:
// the center then moves by less than this fraction of the surface's size.
constexpr double kNegligible = 1e-7;

}  // namespace

CorCenters computeCorCenters(const Mesh& mesh, const SkinWeights& w, const CorOptions& options) {
    const int n = w.vertexCount();
    CorCenters out;
    out.centers.assign(mesh.positions.begin(), mesh.positions.begin() + std::min<std::size_t>(n, mesh.positions.size()));
    out.centers.resize(static_cast<std::size_t>(n), Vec3::Zero());
    out.fallback.assign(static_cast<std::size_t>(n), 1);
    if (n == 0) return out;

    std::uint64_t joints = 1;
    for (std::uint32_t j : w.joints) joints = std::max<std::uint64_t>(joints, std::uint64_t(j) + 1);
    double totalArea = 0;
    const PairEntries pe = buildPairEntries(mesh, w, joints, static_cast<std::uint32_t>(std::max(options.weightBins, 0)), totalArea);

    // Vertices with identical rows share one center: compute each distinct row once.
    std::unordered_map<std::string, std::uint32_t> rowIndex;
    std::vector<Row> distinct;
    std::vector<std::uint32_t> rowOf(static_cast<std::size_t>(n));
    for (int v = 0; v < n; ++v) {
        Row row = weightRow(w, static_cast<std::uint32_t>(v));
        const auto [it, added] = rowIndex.try_emplace(rowKey(row), static_cast<std::uint32_t>(distinct.size()));
        if (added) distinct.push_back(std::move(row));
        rowOf[v] = it->second;
    }

    std::vector<Vec3> centerOfRow(distinct.size(), Vec3::Zero());
    std::vector<std::uint8_t> hasCenter(distinct.size(), 0);
    const float invSigma2 = 1.0f / (options.sigma * options.sigma);
    static const SumPair sumPairs = bestSumPair();
    std::atomic<std::size_t> next{0};
    constexpr std::size_t kChunk = 64;  // rows cost very different amounts: hand them out in small chunks
    ThreadPool& pool = options.pool ? *options.pool : ThreadPool::shared();
    pool.run(pool.threadCount(), [&](int) {
        std::vector<PairTerm> pairs;
        for (std::size_t r0; (r0 = next.fetch_add(kChunk)) < distinct.size();) {
            for (std::size_t r = r0; r < std::min(r0 + kChunk, distinct.size()); ++r) {
                const Row& row = distinct[r];
                if (row.size() < 2) continue;
                // The row's joint pairs, most promising first: a pair can add at most
                // x y bound to the denominator (the Gaussian is at most 1).
                pairs.clear();
                double self = 0;
                for (std::size_t p = 0; p < row.size(); ++p)
                    for (std::size_t q = p + 1; q < row.size(); ++q) {
                        const double xy = double(row[p].second) * row[q].second;
                        self += xy * xy;
                        const std::ptrdiff_t pair = pe.find(row[p].first * joints + row[q].first);
                        if (pair >= 0) pairs.push_back({xy * pe.bound[pair], xy, row[p].second, row[q].second, pair});
                    }
                std::sort(pairs.begin(), pairs.end(), [](const auto& u, const auto& v) { return u.most > v.most; });
                double den = 0, nx = 0, ny = 0, nz = 0;
                for (const PairTerm& t : pairs) {
                    // What is left can move the center by less than kNegligible of the
                    // surface's size: stop.
                    if (den > 0 && t.most * (pairs.size()) < kNegligible * den) break;
                    const PairSums sum = sumPairs(pe, pe.offsets[t.pair], pe.offsets[t.pair + 1], t.x, t.y, invSigma2);
                    den += t.xy * sum.den;
                    nx += t.xy * sum.x;
                    ny += t.xy * sum.y;
                    nz += t.xy * sum.z;
                }
                // (Both sums carry the same factor 2 of the ordered pairs j != k; it cancels.)
                if (den > 0 && den >= options.minSimilarityFraction * self * totalArea) {
                    centerOfRow[r] = Vec3(float(nx / den), float(ny / den), float(nz / den));
                    hasCenter[r] = 1;
                }
            }
        }
    });

    for (int v = 0; v < n; ++v) {
        const std::uint32_t r = rowOf[v];
        if (hasCenter[r]) {
            out.centers[v] = centerOfRow[r];
            out.fallback[v] = 0;
        } else {
            ++out.fallbackCount;
            if (distinct[r].size() < 2) ++out.singleJointCount;
        }
    }
    return out;
}

std::vector<std::int32_t> sharedJointPairs(const SkinWeights& weights) {
    const int joints =
        weights.joints.empty() ? 0 : static_cast<int>(*std::max_element(weights.joints.begin(), weights.joints.end())) + 1;
    if (joints > skinning_detail::kCorPaletteJoints) return {};
    std::vector<std::uint8_t> shares(static_cast<std::size_t>(joints) * joints, 0);
    for (int v = 0; v < weights.vertexCount(); ++v)
        for (auto i = weights.offsets[v]; i < weights.offsets[v + 1]; ++i)
            for (auto k = weights.offsets[v]; k < weights.offsets[v + 1]; ++k)
                if (weights.weights[i] > 0.0f && weights.weights[k] > 0.0f && weights.joints[i] != weights.joints[k])
                    shares[weights.joints[i] * joints + weights.joints[k]] = 1;
    // Breadth first from each joint not reached yet; a pair is listed from the first of its
    // two joints the walk leaves.
    std::vector<std::int32_t> pairs;
    std::vector<std::uint8_t> reached(joints, 0), left(joints, 0);
    std::vector<int> queue;
    for (int root = 0; root < joints; ++root) {
        if (reached[root]) continue;
        reached[root] = 1;
        queue.assign(1, root);
        for (std::size_t i = 0; i < queue.size(); ++i) {
            const int a = queue[i];
            left[a] = 1;
            for (int b = 0; b < joints; ++b) {
                if (!shares[a * joints + b] || left[b]) continue;
                pairs.push_back(a);
                pairs.push_back(b);
                if (!reached[b]) {
                    reached[b] = 1;
                    queue.push_back(b);
                }
            }
        }
    }
    return pairs;
}

std::shared_ptr<const CorData> corData(const Character& c) {
    return c.derived.get<CorData>("cor centers", [&] {
        auto data = std::make_shared<CorData>();
        data->centers = computeCorCenters(c.mesh, c.weights);
        packedSkin(c)->packPositions(data->centers.centers, data->packedCenters);
        data->sharedJointPairs = sharedJointPairs(c.weights);
        return std::shared_ptr<const CorData>(std::move(data));
    });
}

}  // namespace marionette
