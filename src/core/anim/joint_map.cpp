#include "core/anim/joint_map.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <unordered_map>

#include "core/io/text_scanner.hpp"

namespace marionette {

namespace {

// Index by name: exact first, then normalized, then a plain index.
int findJoint(const Skeleton& s, std::string_view text) {
    const int exact = s.find(std::string(text));
    if (exact >= 0) return exact;
    const std::string wanted = normalizedJointName(text);
    for (int j = 0; j < s.size(); ++j)
        if (normalizedJointName(s.joint(j).name) == wanted) return j;
    int index = -1;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), index);
    if (ec == std::errc() && end == text.data() + text.size() && index >= 0 && index < s.size()) return index;
    return -1;
}

}  // namespace

int JointMap::mappedCount() const {
    return static_cast<int>(std::count_if(sourceOf.begin(), sourceOf.end(), [](int s) { return s >= 0; }));
}

std::string normalizedJointName(std::string_view name) {
    const std::size_t cut = name.find_last_of(":|");
    if (cut != std::string_view::npos) name.remove_prefix(cut + 1);
    std::string out;
    for (char c : name)
        if (c != ' ' && c != '_' && c != '-' && c != '.' && c != '\t') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

JointMap mapJointsByName(const Skeleton& source, const Skeleton& target) {
    std::unordered_map<std::string, int> byName;
    for (int j = source.size() - 1; j >= 0; --j) byName[normalizedJointName(source.joint(j).name)] = j;  // the first wins
    JointMap map;
    map.sourceOf.assign(static_cast<std::size_t>(target.size()), -1);
    for (int j = 0; j < target.size(); ++j) {
        const auto it = byName.find(normalizedJointName(target.joint(j).name));
        if (it != byName.end() && !it->first.empty()) map.sourceOf[j] = it->second;
    }
    return map;
}

JointMap parseJointMap(std::string_view text, const std::string& file, const Skeleton& source, const Skeleton& target) {
    TextScanner in(text, file);
    std::vector<int> explicitSource(static_cast<std::size_t>(target.size()), -2);  // -2: not in the file
    while (in.nextLine()) {
        const auto& f = in.fields();
        if (f.empty()) continue;
        if (f.size() != 2) in.fail("expected 'SOURCE_JOINT TARGET_JOINT' (names or indices), got " + std::to_string(f.size()) + " fields");
        const int t = findJoint(target, f[1]);
        if (t < 0) in.fail("the target has no joint " + quoted(f[1]));
        if (explicitSource[t] != -2) in.fail("target joint " + quoted(f[1]) + " is mapped twice");
        const int s = f[0] == "-" ? -1 : findJoint(source, f[0]);
        if (s < 0 && f[0] != "-") in.fail("the source has no joint " + quoted(f[0]));
        explicitSource[t] = s;
    }
    JointMap map = mapJointsByName(source, target);
    for (int j = 0; j < target.size(); ++j)
        if (explicitSource[j] != -2) map.sourceOf[j] = explicitSource[j];
    return map;
}

JointMap readJointMap(const std::string& path, const Skeleton& source, const Skeleton& target) {
    return parseJointMap(readTextFile(path), path, source, target);
}

}  // namespace marionette
