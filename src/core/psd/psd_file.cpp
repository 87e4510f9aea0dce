#include "core/psd/psd_file.hpp"

#include <filesystem>

#include "core/io/text_scanner.hpp"

namespace marionette {

namespace {

std::string resolve(std::string_view path, const std::string& folder) {
    const std::filesystem::path p(path);
    if (folder.empty() || p.is_absolute()) return std::string(path);
    return (std::filesystem::path(folder) / p).lexically_normal().string();
}

}  // namespace

PsdFile parsePsd(std::string_view text, const std::string& source, const std::string& folder) {
    PsdFile file;
    file.source = source;
    TextScanner scan(text, source);
    while (scan.nextLine()) {
        const auto& f = scan.fields();
        if (f.empty()) continue;
        if (f[0] == "pose") {
            if (f.size() != 4 || f[2] != "mesh")
                scan.fail("an example is 'pose FILE.pose mesh FILE.obj', got " + std::to_string(f.size()) + " fields");
            file.examples.push_back({resolve(f[1], folder), resolve(f[3], folder), scan.lineNumber()});
        } else if (f[0] == "joints") {
            if (file.jointsLine != 0)
                scan.fail("a second 'joints' line (the first is line " + std::to_string(file.jointsLine) + ")");
            if (f.size() < 2) scan.fail("'joints' names at least one joint (a name or an index)");
            for (std::size_t k = 1; k < f.size(); ++k) file.joints.emplace_back(f[k]);
            file.jointsLine = scan.lineNumber();
        } else {
            scan.fail("unknown line " + quoted(f[0]) + ": expected 'pose FILE.pose mesh FILE.obj' or 'joints J ...'");
        }
    }
    if (file.examples.empty()) throw InputError(source, 0, "no examples: expected lines 'pose FILE.pose mesh FILE.obj'");
    return file;
}

PsdFile readPsd(const std::string& path) {
    const std::string text = readTextFile(path);
    return parsePsd(text, path, std::filesystem::path(path).parent_path().string());
}

std::string formatPsd(const PsdFile& file) {
    std::string out = "# pose-space deformation examples: pose FILE.pose mesh FILE.obj\n";
    for (const PsdFileExample& e : file.examples) out += "pose " + e.pose + " mesh " + e.mesh + "\n";
    if (!file.joints.empty()) {
        out += "joints";
        for (const std::string& j : file.joints) out += " " + j;
        out += "\n";
    }
    return out;
}

}  // namespace marionette
