#include "render/floor_surface.hpp"

#include <epoxy/gl.h>

namespace marionette::render {

namespace {

// The square [-1, 1]^2 of the floor plane, made from gl_VertexID: no buffers.
const char* const kFloorVertex = R"(#version 330 core
uniform mat4 uViewProjection;
uniform vec3 uCenter;   // on the floor plane
uniform float uRadius;  // half the square's side
out vec3 fWorld;
void main() {
    const vec2 corners[4] = vec2[](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(1.0, 1.0));
    vec2 c = corners[gl_VertexID];
    fWorld = uCenter + uRadius * vec3(c.x, 0.0, c.y);
    gl_Position = uViewProjection * vec4(fWorld, 1.0);
}
)";

// Shadow: 16 taps on a 4x4 grid 1.5 texels apart, each a hardware 2x2 depth comparison
// with bilinear weights: a smooth penumbra about 6 texels wide, the same in every frame.
// Reflection: the mirrored scene where it covers this pixel, faded by the mirrored
// point's height above the floor, got back from the reflection pass's depth.
const char* const kFloorFragment = R"(#version 330 core
in vec3 fWorld;
out vec4 outColor;

uniform vec3 uCenter;
uniform float uRadius;
uniform vec3 uColor;
uniform float uShadowStrength;
uniform float uReflectivity;

uniform int uShadows;
uniform sampler2DShadow uShadowMap;
uniform mat4 uLightViewProjection;
uniform float uShadowTexel;

uniform int uReflection;
uniform sampler2D uReflectionColor;
uniform sampler2D uReflectionDepth;
uniform mat4 uClipToMirroredWorld;
uniform vec3 uViewportOrigin;  // x, y
uniform vec3 uViewportSize;    // width, height
uniform float uFadeHeight;

float shadowAt(vec3 p) {
    vec4 q = uLightViewProjection * vec4(p, 1.0);
    vec3 s = q.xyz / q.w * 0.5 + 0.5;
    if (any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0)))) return 0.0;
    // Beyond the far plane: farther than every caster, so behind whichever covers it.
    float depth = min(s.z, 1.0) - 0.002;
    float lit = 0.0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            vec2 offset = (vec2(float(i), float(j)) - 1.5) * 1.5 * uShadowTexel;
            lit += texture(uShadowMap, vec3(s.xy + offset, depth));
        }
    return 1.0 - lit / 16.0;
}

void main() {
    float rim = 1.0 - smoothstep(0.5 * uRadius, uRadius, distance(fWorld.xz, uCenter.xz));
    vec3 color = uColor;
    if (uShadows != 0) color *= 1.0 - uShadowStrength * shadowAt(fWorld);
    if (uReflection != 0) {
        vec2 uv = (gl_FragCoord.xy - uViewportOrigin.xy) / uViewportSize.xy;
        vec4 mirrored = texture(uReflectionColor, uv);
        float depth = texture(uReflectionDepth, uv).r;
        vec4 w = uClipToMirroredWorld * vec4(vec3(uv, depth) * 2.0 - 1.0, 1.0);
        float height = max(uCenter.y - w.y / w.w, 0.0);
        float fade = exp(-2.5 * height / uFadeHeight);
        color = mix(color, mirrored.rgb, mirrored.a * uReflectivity * fade);
    }
    outColor = vec4(color, 0.92 * rim);
}
)";

enum FloorTextureUnit : int { kUnitShadowMap = 5, kUnitReflectionColor = 6, kUnitReflectionDepth = 7 };

}  // namespace

FloorSurface::FloorSurface() : program_("floor", {kFloorVertex, nullptr, kFloorFragment, {}}) {
    glGenVertexArrays(1, &vao_);
    program_.use();
    program_.set("uShadowMap", int(kUnitShadowMap));
    program_.set("uReflectionColor", int(kUnitReflectionColor));
    program_.set("uReflectionDepth", int(kUnitReflectionDepth));
    glUseProgram(0);
}

FloorSurface::~FloorSurface() { glDeleteVertexArrays(1, &vao_); }

void FloorSurface::draw(const GridLayout& layout, const Mat4& viewProjection, const Viewport& viewport,
                        const ShadowMap* shadows, const FloorReflection* reflection, float fadeHeight) {
    program_.use();
    program_.set("uViewProjection", viewProjection);
    program_.set("uCenter", layout.center);
    program_.set("uRadius", layout.spacing * float(layout.halfCount));
    program_.set("uColor", color);
    program_.set("uShadowStrength", shadowStrength);
    program_.set("uReflectivity", reflectivity);
    program_.set("uShadows", shadows ? 1 : 0);
    if (shadows) {
        glActiveTexture(GL_TEXTURE0 + kUnitShadowMap);
        glBindTexture(GL_TEXTURE_2D, shadows->texture());
        program_.set("uLightViewProjection", shadows->matrix());
        program_.set("uShadowTexel", 1.0f / float(shadows->size()));
    }
    program_.set("uReflection", reflection ? 1 : 0);
    if (reflection) {
        glActiveTexture(GL_TEXTURE0 + kUnitReflectionColor);
        glBindTexture(GL_TEXTURE_2D, reflection->colorTexture());
        glActiveTexture(GL_TEXTURE0 + kUnitReflectionDepth);
        glBindTexture(GL_TEXTURE_2D, reflection->depthTexture());
        program_.set("uClipToMirroredWorld", reflection->clipToMirroredWorld());
        program_.set("uViewportOrigin", Vec3(float(viewport.x), float(viewport.y), 0.0f));
        program_.set("uViewportSize", Vec3(float(viewport.width), float(viewport.height), 0.0f));
        program_.set("uFadeHeight", std::max(fadeHeight, 1e-4f));
    }
    glActiveTexture(GL_TEXTURE0);

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);  // the floor never hides what stands on it
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

}  // namespace marionette::render
