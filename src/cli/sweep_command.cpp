// `marionette sweep MODEL --joint J --axis x|y|z --from A --to B [--steps N]
// [--methods lbs,dqs,cor,mush] -o PLOT.png [--csv OUT.csv]`: turns one joint through a range
// of angles (degrees), measures every method at each step (core/metrics/sweep.hpp) and plots
// the volume change and the edge strain near the joint against the angle.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "cli/psd_option.hpp"
#include "cli/sweep_plot.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/pose_file.hpp"
#include "core/metrics/sweep.hpp"

namespace marionette::cli {

namespace {

struct SweepArgs {
    ModelOptions model;
    PsdOptions psd;
    std::string joint, axis, output, csv, basePose, size = "1000x800";
    double from = 0, to = 90;
    int steps = 31;
    std::vector<std::string> methods;
};

// One color and line style per method of the table, so a method looks the same in every
// plot; styles tell apart lines that lie on top of each other (DQS and CoR in a twist).
void styleFor(const SkinningMethod& m, PlotSeries& s) {
    static const unsigned char palette[][3] = {
        {214, 39, 40}, {31, 119, 180}, {44, 160, 44}, {148, 103, 189}, {255, 127, 14}, {140, 86, 75}};
    const auto all = skinningMethods();
    const std::size_t i = static_cast<std::size_t>(std::find(all.begin(), all.end(), &m) - all.begin());
    std::copy(palette[i % 6], palette[i % 6] + 3, s.rgb);
    s.lineStyle = 1 + static_cast<int>(i % 8);
}

std::string csvOf(const SweepResult& r, const std::vector<const SkinningMethod*>& methods) {
    std::string out =
        "angle_degrees,method,volume_change,near_volume_change,strain_max,strain_mean,strain_p95,near_strain_max,"
        "near_strain_p95,area_change_max,area_change_mean,area_change_p95\n";
    char line[512];
    for (std::size_t step = 0; step < r.degrees.size(); ++step)
        for (std::size_t m = 0; m < methods.size(); ++m) {
            const SweepMeasure& s = r.byMethod[m][step];
            std::snprintf(line, sizeof line, "%.6g,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", r.degrees[step],
                          methods[m]->id, s.whole.volumeChange(), s.near.volumeChange(), s.whole.strain.max,
                          s.whole.strain.mean, s.whole.strain.p95, s.near.strain.max, s.near.strain.p95,
                          s.whole.areaChange.max, s.whole.areaChange.mean, s.whole.areaChange.p95);
            out += line;
        }
    return out;
}

void run(const SweepArgs& args) {
    int width = 0, height = 0;
    char x = 0, extra = 0;
    if (std::sscanf(args.size.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 || (x != 'x' && x != 'X') ||
        width < 200 || height < 200 || width > 8192 || height > 8192)
        throw CLI::ValidationError("--size", "'" + args.size + "' is not WIDTHxHEIGHT with each 200..8192");
    const std::string ext = args.output.size() >= 4 ? args.output.substr(args.output.size() - 4) : "";
    if (ext != ".png" && ext != ".PNG") throw CLI::ValidationError("--output", "'" + args.output + "': the plot is a .png");

    const CharacterPtr c = args.model.load();
    printWarnings(*c);
    if (!c->hasMesh()) throw CLI::ValidationError("MODEL", c->name + " has no mesh to measure");
    SweepSpec spec;
    spec.joint = jointFromArgument(c->skeleton, args.joint, "--joint");
    spec.axis = args.axis[0] - 'x';
    spec.fromDegrees = args.from;
    spec.toDegrees = args.to;
    spec.steps = args.steps;
    if (args.methods.empty())
        for (const SkinningMethod* m : skinningMethods()) spec.methods.push_back(m);
    for (const std::string& id : args.methods) spec.methods.push_back(&methodFromId(id));
    if (!args.basePose.empty()) spec.base = readPose(args.basePose, c->skeleton);
    spec.correctives = args.psd.load(c);
    const SweepResult result = sweepJoint(c, spec);

    const std::string jointName = std::to_string(spec.joint) + " (" + c->skeleton.joint(spec.joint).name + ")";
    std::string near = "joint " + std::to_string(spec.joint);
    if (result.nearJoints.size() > 1) near += " and its parent " + std::to_string(result.nearJoints[1]);
    PlotSpec plot;
    plot.width = width;
    plot.height = height;
    plot.title = c->name + ": joint " + jointName + " turned about its " + args.axis + " axis" + args.psd.describe();
    plot.subtitle = "measured near the joint: the surface that " + near + " dominate" +
                    (result.nearJoints.size() > 1 ? "" : "s");
    plot.xLabel = "angle (degrees)";
    plot.panels.resize(2);
    plot.panels[0].yLabel = "volume change (%)";
    plot.panels[1].yLabel = "edge strain p95 (%)";
    for (std::size_t m = 0; m < spec.methods.size(); ++m) {
        PlotSeries volume, strain;
        volume.label = strain.label = spec.methods[m]->shortLabel;
        styleFor(*spec.methods[m], volume);
        styleFor(*spec.methods[m], strain);
        for (std::size_t step = 0; step < result.degrees.size(); ++step) {
            const SweepMeasure& s = result.byMethod[m][step];
            volume.x.push_back(result.degrees[step]);
            volume.y.push_back(100.0 * s.near.volumeChange());
            strain.x.push_back(result.degrees[step]);
            strain.y.push_back(100.0 * s.near.strain.p95);
        }
        plot.panels[0].series.push_back(std::move(volume));
        plot.panels[1].series.push_back(std::move(strain));
    }
    // The CSV first: a plot that fails leaves no half of the results behind either.
    if (!args.csv.empty()) writeFileAtomically(args.csv, csvOf(result, spec.methods));
    writePlotPng(args.output, plot);
    std::printf("sweep of joint %s about %s, %g to %g degrees in %d steps, %zu methods; near the joint = the regions of %s\n",
                jointName.c_str(), args.axis.c_str(), args.from, args.to, args.steps, spec.methods.size(), near.c_str());
}

}  // namespace

void addSweepCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("sweep", "Turn one joint through a range of angles and plot each method's volume change "
                                            "and edge strain near it (PNG, and CSV)");
    auto args = std::make_shared<SweepArgs>();
    args->model.add(*cmd);
    cmd->add_option("--joint,-j", args->joint, "The joint to turn (a name or an index)")->required();
    cmd->add_option("--axis", args->axis, "The joint's local axis to turn about")->required()->check(CLI::IsMember({"x", "y", "z"}));
    cmd->add_option("--from", args->from, "First angle, degrees")->required();
    cmd->add_option("--to", args->to, "Last angle, degrees")->required();
    cmd->add_option("--steps", args->steps, "Angles sampled, both ends included")->capture_default_str()->check(CLI::Range(2, 10000));
    std::string help = "Skinning methods, a comma list (default: all):";
    for (const SkinningMethod* m : skinningMethods()) help += std::string(" ") + m->id;
    cmd->add_option("--methods", args->methods, help)->delimiter(',')->check(CLI::IsMember(skinningMethodIds()));
    cmd->add_option("--pose,-p", args->basePose, "Base pose file for the other joints (default: the rest pose)");
    args->psd.add(*cmd);
    cmd->add_option("-o,--output", args->output, "The plot, .png")->required();
    cmd->add_option("--csv", args->csv, "Also write every measure at every step as CSV (fractions, not percentages)");
    cmd->add_option("--size", args->size, "Plot size WIDTHxHEIGHT")->capture_default_str();
    cmd->final_callback([args] { run(*args); });
}

}  // namespace marionette::cli
