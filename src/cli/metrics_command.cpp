// `marionette metrics MODEL (--pose P | --anim ...) [--method M]... [--json]`: how much each
// skinning method distorts the mesh in a pose (core/metrics/deformation_metrics.hpp).
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "cli/psd_option.hpp"
#include "core/metrics/deformation_metrics.hpp"
#include "core/scene/instance.hpp"

namespace marionette::cli {

namespace {

struct MetricsArgs {
    ModelOptions model;
    PoseOptions pose;
    PsdOptions psd;
    std::vector<std::string> methods;
    std::string reference = "lbs";
    bool json = false;
};

struct MethodMetrics {
    const SkinningMethod* method;
    DeformationMetrics metrics;
};

std::string percent(double fraction) {
    char text[32];
    std::snprintf(text, sizeof text, "%+.2f%%", 100.0 * fraction);
    return text;
}

std::string unsignedPercent(double fraction) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f%%", 100.0 * fraction);
    return text;
}

nlohmann::json spreadJson(const Spread& s) { return {{"max", s.max}, {"mean", s.mean}, {"p95", s.p95}}; }

// A face by its index and its corners, as the OBJ's vertex order numbers them (from 0).
nlohmann::json faceJson(const Character& c, int face) {
    const Triangle& t = c.mesh.triangles[static_cast<std::size_t>(face)];
    return {{"index", face}, {"vertices", {t[0], t[1], t[2]}}};
}

void printJson(const Character& c, const MetricsArgs& args, const MetricsBasis& basis,
               const std::vector<MethodMetrics>& results) {
    const MeshParts& parts = basis.parts();
    nlohmann::json out;
    out["model"] = c.name;
    out["pose"] = args.pose.given() ? args.pose.pose : "rest";
    if (args.psd.given()) out["psd"] = args.psd.path;
    out["vertices"] = c.mesh.vertexCount();
    out["triangles"] = c.mesh.triangleCount();
    out["parts"] = parts.partCount();
    out["closedParts"] = parts.closedCount();
    out["closed"] = parts.partCount() > 0 && parts.allClosed();
    out["restVolume"] = basis.restVolume();
    out["reference"] = args.reference;
    nlohmann::json methods = nlohmann::json::array();
    for (const MethodMetrics& r : results) {
        const DeformationMetrics& m = r.metrics;
        nlohmann::json j;
        j["id"] = r.method->id;
        j["volume"] = m.volume;
        j["volumeChange"] = parts.closedCount() > 0 ? nlohmann::json(m.volumeChange()) : nlohmann::json(nullptr);
        j["strain"] = spreadJson(m.strain);
        j["areaChange"] = spreadJson(m.areaChange);
        j["maxNormalDeviationDegrees"] = m.maxNormalDeviationDegrees;
        j["flippedFaces"] = m.flippedFaces;
        j["worstNormalFace"] = m.worstNormalFace < 0 ? nlohmann::json(nullptr) : faceJson(c, m.worstNormalFace);
        nlohmann::json regions = nlohmann::json::array();
        for (const RegionVolume& region : m.regions)
            regions.push_back({{"joint", region.joint},
                               {"name", c.skeleton.joint(region.joint).name},
                               {"restVolume", region.restVolume},
                               {"volume", region.volume},
                               {"change", region.change()}});
        j["regions"] = regions;
        methods.push_back(j);
    }
    out["methods"] = methods;
    std::printf("%s\n", out.dump(2).c_str());
}

void printText(const Character& c, const MetricsArgs& args, const MetricsBasis& basis,
               const std::vector<MethodMetrics>& results) {
    const MeshParts& parts = basis.parts();
    std::printf("metrics of %s%s%s: %d vertices, %d triangles\n", c.name.c_str(), args.pose.describe().c_str(),
                args.psd.describe().c_str(), c.mesh.vertexCount(), c.mesh.triangleCount());
    if (parts.partCount() == 0)
        std::printf("mesh: no triangles, no volume\n");
    else if (parts.allClosed())
        std::printf("mesh: closed (%d part%s), rest volume %.6g\n", parts.partCount(), parts.partCount() == 1 ? "" : "s",
                    basis.restVolume());
    else if (parts.closedCount() == 0)
        std::printf("mesh: not closed (%d part%s, none closed): no volume to compare\n", parts.partCount(),
                    parts.partCount() == 1 ? "" : "s");
    else
        std::printf("mesh: not closed: %d of %d parts are open; volumes are of the %d closed part%s (rest volume %.6g)\n",
                    parts.partCount() - parts.closedCount(), parts.partCount(), parts.closedCount(),
                    parts.closedCount() == 1 ? "" : "s", basis.restVolume());
    std::printf("strain: |edge length / rest length - 1|; area: |triangle area / rest area - 1|; normals: the largest "
                "angle between a face's normal and %s's\n\n",
                args.reference.c_str());
    std::printf("%-6s %9s | %-23s | %-23s | %-10s | %s\n", "method", "volume", "   edge strain", "   area change",
                "normal dev", "flipped");
    std::printf("%-6s %9s | %7s %7s %7s | %7s %7s %7s | %10s | %s\n", "", "change", "max", "mean", "p95", "max", "mean",
                "p95", "(degrees)", "(> 90 deg)");
    for (const MethodMetrics& r : results) {
        const DeformationMetrics& m = r.metrics;
        std::printf("%-6s %9s | %7s %7s %7s | %7s %7s %7s | %10.2f | %d\n", r.method->id,
                    parts.closedCount() > 0 ? percent(m.volumeChange()).c_str() : "n/a",
                    unsignedPercent(m.strain.max).c_str(), unsignedPercent(m.strain.mean).c_str(),
                    unsignedPercent(m.strain.p95).c_str(), unsignedPercent(m.areaChange.max).c_str(),
                    unsignedPercent(m.areaChange.mean).c_str(), unsignedPercent(m.areaChange.p95).c_str(),
                    m.maxNormalDeviationDegrees, m.flippedFaces);
    }
    for (const MethodMetrics& r : results)
        if (r.metrics.worstNormalFace >= 0 && r.metrics.maxNormalDeviationDegrees > 0) {
            const Triangle& t = c.mesh.triangles[static_cast<std::size_t>(r.metrics.worstNormalFace)];
            std::printf("%s: the worst face is %d (vertices %u %u %u, from 0), %.2f degrees off %s\n", r.method->id,
                        r.metrics.worstNormalFace, t[0], t[1], t[2], r.metrics.maxNormalDeviationDegrees,
                        args.reference.c_str());
        }
    if (results.empty() || results[0].metrics.regions.empty()) return;
    std::printf("\nvolume change of each joint's region (the surface it dominates, closed over its cuts):\n");
    std::printf("%-20s", "joint");
    for (const MethodMetrics& r : results) std::printf(" %9s", r.method->id);
    std::printf("\n");
    for (std::size_t i = 0; i < results[0].metrics.regions.size(); ++i) {
        const int joint = results[0].metrics.regions[i].joint;
        const std::string label = std::to_string(joint) + " " + c.skeleton.joint(joint).name;
        std::printf("%-20s", label.c_str());
        for (const MethodMetrics& r : results) std::printf(" %9s", percent(r.metrics.regions[i].change()).c_str());
        std::printf("\n");
    }
}

void run(const MetricsArgs& args) {
    const Asset asset = args.model.loadAsset();
    const CharacterPtr c = pickCharacter(asset, args.model.spec());
    printWarnings(*c);
    if (!c->hasMesh()) throw CLI::ValidationError("MODEL", c->name + " has no mesh to measure");
    const auto basis = metricsBasis(*c);
    Instance instance(c);
    instance.setPose(args.pose.resolve(asset, c));
    instance.setCorrectives(args.psd.load(c));

    std::vector<const SkinningMethod*> methods;
    if (args.methods.empty())
        for (const SkinningMethod* m : skinningMethods()) methods.push_back(m);
    for (const std::string& id : args.methods) methods.push_back(&methodFromId(id));
    const std::vector<Vec3>& reference = instance.positions(methodFromId(args.reference));

    std::vector<MethodMetrics> results;
    for (const SkinningMethod* m : methods) results.push_back({m, basis->measure(instance.positions(*m), reference)});
    if (args.json) printJson(*c, args, *basis, results);
    else printText(*c, args, *basis, results);
}

}  // namespace

void addMetricsCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("metrics", "Measure each skinning method's artifacts in a pose: volume, joint regions, "
                                              "edge strain, triangle areas, normals");
    auto args = std::make_shared<MetricsArgs>();
    args->model.add(*cmd);
    args->pose.add(*cmd);
    std::string help = "Skinning methods to measure (repeat, or a comma list; default: all):";
    for (const SkinningMethod* m : skinningMethods()) help += std::string(" ") + m->id;
    cmd->add_option("--method,-m", args->methods, help)->delimiter(',')->check(CLI::IsMember(skinningMethodIds()));
    cmd->add_option("--reference", args->reference, "The method whose face normals the others are compared with")
        ->check(CLI::IsMember(skinningMethodIds()))
        ->capture_default_str();
    args->psd.add(*cmd);
    cmd->add_flag("--json", args->json, "Print JSON (fractions, not percentages) instead of tables");
    cmd->final_callback([args] { run(*args); });
}

}  // namespace marionette::cli
