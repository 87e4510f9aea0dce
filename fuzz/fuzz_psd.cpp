// Fuzzes parsePsd (pose-space deformation example files: `pose FILE.pose mesh FILE.obj`
// lines and an optional `joints` line), then checks what it accepted: at least one example,
// every path non-empty and resolved under the folder when relative, every example's line
// inside the text, and formatPsd's text reads back as the same examples and joints.
#include <cstddef>
#include <cstdint>

#include "core/psd/psd_file.hpp"
#include "fuzz_support.hpp"

using namespace marionette;
using marionette::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::asText(data, size);
    fuzz::acceptOrReject(text, "fuzz.psd", [&] {
        const PsdFile f = parsePsd(text, "fuzz.psd", "");
        require(!f.examples.empty(), "at least one example");
        const int lines = fuzz::countLines(text);
        for (const PsdFileExample& e : f.examples) {
            require(!e.pose.empty() && !e.mesh.empty(), "paths are not empty");
            require(e.line >= 1 && e.line <= lines, "an example's line is inside the text");
        }
        require(f.joints.empty() == (f.jointsLine == 0), "joints come with their line");
        // What formatPsd writes reads back the same (paths as written: no folder).
        const PsdFile back = parsePsd(formatPsd(f), "back.psd", "");
        require(back.examples.size() == f.examples.size(), "the examples read back");
        for (std::size_t k = 0; k < f.examples.size(); ++k)
            require(back.examples[k].pose == f.examples[k].pose && back.examples[k].mesh == f.examples[k].mesh,
                    "each example's paths read back");
        require(back.joints == f.joints, "the joints read back");
        // A folder resolves relative paths and keeps absolute ones.
        const PsdFile placed = parsePsd(text, "fuzz.psd", "/base");
        for (std::size_t k = 0; k < f.examples.size(); ++k)
            require(placed.examples[k].pose.front() == '/', "relative paths resolve under the folder");
    });
    return 0;
}
