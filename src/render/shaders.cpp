#include "render/shaders.hpp"

namespace marionette::render::shaders {

// Skinning on the GPU reads the same compressed rows (CSR) as the CPU kernels, so a
// vertex may have any number of influences: aInfluences = (first entry, count) into the
// joint and weight buffers. uJointData holds each joint's data in the layout of the
// variant that uSkinning names (gpu_skinning.cpp): for linear blend, M_j = T_j * B_j^-1 as
// three texels (its top three rows); for dual quaternions, two texels (real part, dual
// part; x, y, z, w); for optimized centers of rotation, four (the matrix's three rows,
// then its rotation's quaternion), with each vertex's center in aCenter. Positions are
// skinned in the character's space, then placed in the world by uModel.
const char* const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
layout(location = 3) in uvec2 aInfluences;
layout(location = 4) in vec3 aCenter;  // CoR's center of rotation (variant "cor" only)
layout(location = 5) in vec2 aUv;  // texture coordinates, t = 0 at the image's top row

uniform mat4 uViewProjection;
uniform mat4 uView;
uniform mat4 uModel;     // the instance's placement
uniform int uSkinning;  // 0: positions are already skinned; 1: linear blend; 2: dual quaternions;
                        // 3: optimized centers of rotation
uniform usamplerBuffer uInfluenceJoints;
uniform samplerBuffer uInfluenceWeights;
uniform samplerBuffer uJointData;

out vec3 vWorldPosition;  // the skinned position in the character's space: what transform feedback reads back
out vec3 fViewPosition;
out vec3 fViewNormal;
out vec3 fColor;
out vec2 fUv;

void skinLinearBlend(inout vec3 p, inout vec3 n) {
    vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
    for (uint k = 0u; k < aInfluences.y; ++k) {
        int entry = int(aInfluences.x + k);
        int j = int(texelFetch(uInfluenceJoints, entry).r);
        float w = texelFetch(uInfluenceWeights, entry).r;
        r0 += w * texelFetch(uJointData, 3 * j);
        r1 += w * texelFetch(uJointData, 3 * j + 1);
        r2 += w * texelFetch(uJointData, 3 * j + 2);
    }
    vec4 h = vec4(p, 1.0);
    p = vec3(dot(r0, h), dot(r1, h), dot(r2, h));
    n = vec3(dot(r0.xyz, n), dot(r1.xyz, n), dot(r2.xyz, n));
}

void skinDualQuaternion(inout vec3 p, inout vec3 n) {
    vec4 real = vec4(0.0), dual = vec4(0.0);
    vec4 pivot = vec4(0.0, 0.0, 0.0, 1.0);
    for (uint k = 0u; k < aInfluences.y; ++k) {
        int entry = int(aInfluences.x + k);
        int j = int(texelFetch(uInfluenceJoints, entry).r);
        float w = texelFetch(uInfluenceWeights, entry).r;
        vec4 qr = texelFetch(uJointData, 2 * j);
        vec4 qd = texelFetch(uJointData, 2 * j + 1);
        // Antipodality: q and -q are the same rotation; blend all on the first one's side.
        if (k == 0u) pivot = qr;
        if (dot(qr, pivot) < 0.0) w = -w;
        real += w * qr;
        dual += w * qd;
    }
    float len = length(real);
    real /= len;
    dual /= len;
    vec3 t = 2.0 * (real.w * dual.xyz - dual.w * real.xyz + cross(real.xyz, dual.xyz));
    p = p + 2.0 * cross(real.xyz, cross(real.xyz, p) + real.w * p) + t;
    n = n + 2.0 * cross(real.xyz, cross(real.xyz, n) + real.w * n);
}

// Optimized centers of rotation (Le and Hodgins 2016), as the CPU kernel: the blended
// quaternion turns the vertex about its center, which moves as LBS moves it.
void skinCenterOfRotation(inout vec3 p, inout vec3 n) {
    vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0), q = vec4(0.0);
    vec4 pivot = vec4(0.0, 0.0, 0.0, 1.0);
    for (uint k = 0u; k < aInfluences.y; ++k) {
        int entry = int(aInfluences.x + k);
        int j = int(texelFetch(uInfluenceJoints, entry).r);
        float w = texelFetch(uInfluenceWeights, entry).r;
        r0 += w * texelFetch(uJointData, 4 * j);
        r1 += w * texelFetch(uJointData, 4 * j + 1);
        r2 += w * texelFetch(uJointData, 4 * j + 2);
        vec4 qj = texelFetch(uJointData, 4 * j + 3);
        if (k == 0u) pivot = qj;
        q += (dot(qj, pivot) < 0.0 ? -w : w) * qj;
    }
    float len = length(q);
    q = len > 0.0 ? q / len : vec4(0.0);
    vec4 c = vec4(aCenter, 1.0);
    vec3 d = p - aCenter;
    p = d + 2.0 * cross(q.xyz, cross(q.xyz, d) + q.w * d) + vec3(dot(r0, c), dot(r1, c), dot(r2, c));
    n = n + 2.0 * cross(q.xyz, cross(q.xyz, n) + q.w * n);
}

void main() {
    vec3 p = aPosition;
    vec3 n = aNormal;
    if (uSkinning == 1) skinLinearBlend(p, n);
    else if (uSkinning == 2) skinDualQuaternion(p, n);
    else if (uSkinning == 3) skinCenterOfRotation(p, n);
    vWorldPosition = p;
    vec4 world = uModel * vec4(p, 1.0);
    fViewPosition = (uView * world).xyz;
    fViewNormal = mat3(uView) * (transpose(inverse(mat3(uModel))) * n);
    fColor = aColor;
    fUv = aUv;
    gl_Position = uViewProjection * world;
}
)";

// A key light, a dim fill from the other side, a sky/ground ambient and a little specular,
// in camera space, computed in linear light and encoded back to sRGB. Surfaces are lit from
// whichever side faces the eye, so meshes with mixed winding still look right. The surface
// color is the vertex color (sRGB), or with uMaterial a material's: its linear base color
// factor times its base color texture (sRGB storage, so sampled as linear).
const char* const kLitFragment = R"(#version 330 core
in vec3 fViewPosition;
in vec3 fViewNormal;
in vec3 fColor;
in vec2 fUv;
out vec4 outColor;

uniform vec3 uLightDirection;  // towards the key light, camera space, unit length
uniform int uFlat;             // 1: ignore fViewNormal, use the face's own normal
uniform int uMaterial;         // 0: fColor; 1: uBaseColor (times the texture with uTextured)
uniform vec4 uBaseColor;
uniform int uTextured;
uniform sampler2D uBaseColorTexture;

void main() {
    vec3 v = normalize(-fViewPosition);
    vec3 n = length(fViewNormal) > 0.0 ? normalize(fViewNormal) : v;
    // Flat shading: the face's normal, made here from the skinned positions. Across one
    // triangle the position is linear, so its screen derivatives span the triangle's plane
    // and their cross product is the face normal, whether the CPU or the GPU skinned it.
    if (uFlat != 0) n = normalize(cross(dFdx(fViewPosition), dFdy(fViewPosition)));
    if (dot(n, v) < 0.0) n = -n;
    vec3 fillDirection = normalize(vec3(-uLightDirection.x, 0.2, 0.5));
    vec3 albedo = pow(fColor, vec3(2.2));
    if (uMaterial != 0) {
        albedo = uBaseColor.rgb;
        if (uTextured != 0) albedo *= texture(uBaseColorTexture, fUv).rgb;
    }
    float key = max(dot(n, uLightDirection), 0.0);
    float fill = max(dot(n, fillDirection), 0.0);
    vec3 ambient = mix(vec3(0.10, 0.09, 0.08), vec3(0.16, 0.18, 0.22), 0.5 + 0.5 * n.y);
    float specular = pow(max(dot(n, normalize(uLightDirection + v)), 0.0), 48.0) * 0.18;
    vec3 linear = albedo * (ambient + 0.85 * key + 0.25 * fill) + vec3(specular * key);
    outColor = vec4(pow(linear, vec3(1.0 / 2.2)), 1.0);
}
)";

const char* const kSolidVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModelView;
uniform mat3 uNormalMatrix;
uniform mat4 uProjection;
uniform vec3 uColor;

out vec3 fViewPosition;
out vec3 fViewNormal;
out vec3 fColor;
out vec2 fUv;

void main() {
    vec4 viewPosition = uModelView * vec4(aPosition, 1.0);
    fUv = vec2(0.0);
    fViewPosition = viewPosition.xyz;
    fViewNormal = uNormalMatrix * aNormal;
    fColor = uColor;
    gl_Position = uProjection * viewPosition;
}
)";

const char* const kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;

uniform mat4 uViewProjection;

out vec4 fColor;
out vec2 fPlane;

void main() {
    fColor = aColor;
    fPlane = aPosition.xz;
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
)";

// The fade is per fragment: a line's two ends both lie on the rim, where it is invisible.
const char* const kLineFragment = R"(#version 330 core
in vec4 fColor;
in vec2 fPlane;
out vec4 outColor;

uniform vec3 uCenter;
uniform float uRadius;

void main() {
    float fade = 1.0 - smoothstep(0.5 * uRadius, uRadius, distance(fPlane, uCenter.xz));
    outColor = vec4(fColor.rgb, fColor.a * fade);
}
)";

const char* const kBackgroundVertex = R"(#version 330 core
out float fHeight;
void main() {
    // One triangle that covers the viewport: (-1,-1), (3,-1), (-1,3).
    vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    fHeight = 0.5 * corner.y + 0.5;
    gl_Position = vec4(corner, 1.0, 1.0);
}
)";

const char* const kBackgroundFragment = R"(#version 330 core
in float fHeight;
out vec4 outColor;
uniform vec3 uTop;
uniform vec3 uBottom;
void main() { outColor = vec4(mix(uBottom, uTop, clamp(fHeight, 0.0, 1.0)), 1.0); }
)";

}  // namespace marionette::render::shaders
