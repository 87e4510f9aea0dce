#include "core/io/assimp/assimp_axes.hpp"

#include <assimp/scene.h>

#include <cmath>
#include <cstdio>

namespace marionette::assimp {

namespace {

// A numeric metadata entry of any type, or `fallback`.
double number(const aiScene& scene, const char* key, double fallback) {
    const aiMetadata* m = scene.mMetaData;
    if (!m) return fallback;
    for (unsigned i = 0; i < m->mNumProperties; ++i) {
        if (std::string(m->mKeys[i].C_Str()) != key) continue;
        const aiMetadataEntry& e = m->mValues[i];
        switch (e.mType) {
            case AI_INT32: return *static_cast<const std::int32_t*>(e.mData);
            case AI_UINT64: return double(*static_cast<const std::uint64_t*>(e.mData));
            case AI_FLOAT: return *static_cast<const float*>(e.mData);
            case AI_DOUBLE: return *static_cast<const double*>(e.mData);
            default: return fallback;
        }
    }
    return fallback;
}

std::string axisName(int axis, int sign) { return std::string(sign < 0 ? "-" : "+") + "XYZ"[axis]; }

std::string unitName(double meters) {
    struct Unit {
        double meters;
        const char* name;
    };
    for (const Unit u : {Unit{1.0, "meters"}, Unit{0.01, "centimeters"}, Unit{0.001, "millimeters"},
                         Unit{0.0254, "inches"}, Unit{0.3048, "feet"}, Unit{0.1, "decimeters"}, Unit{1000.0, "kilometers"}})
        if (std::abs(meters - u.meters) <= 1e-5 * u.meters) return u.name;  // the factor is a float in the file
    char s[48];
    std::snprintf(s, sizeof s, "units of %g m", meters);
    return s;
}

}  // namespace

SourceAxes sourceAxes(const aiScene& scene, const std::string& format) {
    SourceAxes out;
    if (format == "dae") {
        // Assimp's Collada importer has already applied <unit> and <up_axis> at the root node.
        out.units = "meters (Collada's <unit> applied by Assimp)";
        out.upAxis = "+Y (Collada's <up_axis> applied by Assimp)";
        return out;
    }
    if (format != "fbx") {
        out.units = "as in the file (the format states none; glTF's are meters)";
        out.upAxis = "as in the file (taken as +Y)";
        return out;
    }
    const int up = int(number(scene, "UpAxis", 1)), upSign = number(scene, "UpAxisSign", 1) < 0 ? -1 : 1;
    const int front = int(number(scene, "FrontAxis", 2)), frontSign = number(scene, "FrontAxisSign", 1) < 0 ? -1 : 1;
    const int coord = int(number(scene, "CoordAxis", 0)), coordSign = number(scene, "CoordAxisSign", 1) < 0 ? -1 : 1;
    const double unit = number(scene, "UnitScaleFactor", 1.0);  // centimeters per file unit
    const double meters = (std::isfinite(unit) && unit > 0 ? unit : 1.0) * 0.01;
    Mat3 basis = Mat3::Zero();  // rows: the target axes X, Y, Z in the file's terms
    const bool valid = up >= 0 && up < 3 && front >= 0 && front < 3 && coord >= 0 && coord < 3 && up != front &&
                       up != coord && front != coord;
    if (valid) {
        basis(0, coord) = float(coordSign);
        basis(1, up) = float(upSign);
        basis(2, front) = float(frontSign);
    } else {
        basis.setIdentity();
    }
    out.toGltf.matrix().setIdentity();
    out.toGltf.linear() = float(meters) * basis;
    char factor[32];
    std::snprintf(factor, sizeof factor, "%g", unit);
    out.units = unitName(meters) + " (FBX UnitScaleFactor " + factor + ")" + (meters == 1.0 ? "" : ", converted to meters");
    out.upAxis = (valid ? axisName(up, upSign) : std::string("unknown")) + " up, front " +
                 (valid ? axisName(front, frontSign) : std::string("unknown")) + " in the file" +
                 (basis.isIdentity() ? "" : ", converted to +Y up, front +Z");
    return out;
}

}  // namespace marionette::assimp
