#include "render/floor_grid.hpp"

#include <cmath>
#include <epoxy/gl.h>
#include <vector>

namespace marionette::render {

GridLayout gridLayoutFor(const Bounds& scene) {
    const float radius = std::max(scene.radius(), 1e-3f);
    // The largest "nice" spacing (1, 2, 5 x 10^k) no wider than a fifth of the radius.
    const float target = radius / 5.0f;
    const float decade = std::pow(10.0f, std::floor(std::log10(target)));
    float spacing = decade;
    for (float step : {2.0f, 5.0f})
        if (decade * step <= target) spacing = decade * step;
    const Vec3 c = scene.center();
    const Vec3 center(std::round(c.x() / spacing) * spacing, scene.min.y(), std::round(c.z() / spacing) * spacing);
    const int halfCount = int(std::ceil(1.5f * radius / spacing));
    return {scene.min.y(), spacing, halfCount, center};
}

FloorGrid::FloorGrid() {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &buffer_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);
}

FloorGrid::~FloorGrid() {
    glDeleteBuffers(1, &buffer_);
    glDeleteVertexArrays(1, &vao_);
}

void FloorGrid::rebuild(const GridLayout& layout) {
    std::vector<float> data;
    const float extent = layout.spacing * float(layout.halfCount);
    auto vertex = [&](float x, float z, float shade, float alpha) {
        for (float f : {layout.center.x() + x, layout.height, layout.center.z() + z, shade, shade, shade, alpha})
            data.push_back(f);
    };
    for (int i = -layout.halfCount; i <= layout.halfCount; ++i) {
        const float o = layout.spacing * float(i);
        // Every fifth line, and the one through the center, a little stronger.
        const bool major = i % 5 == 0;
        const float shade = major ? 0.75f : 0.55f, alpha = major ? 0.8f : 0.45f;
        vertex(o, -extent, shade, alpha), vertex(o, extent, shade, alpha);
        vertex(-extent, o, shade, alpha), vertex(extent, o, shade, alpha);
    }
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    vertexCount_ = int(data.size() / 7);
    layout_ = layout;
}

void FloorGrid::draw(GlProgram& lines, const Bounds& scene, const Mat4& viewProjection) {
    const GridLayout layout = gridLayoutFor(scene);
    if (vertexCount_ == 0 || layout.height != layout_.height || layout.spacing != layout_.spacing ||
        layout.halfCount != layout_.halfCount || layout.center != layout_.center)
        rebuild(layout);
    lines.use();
    lines.set("uViewProjection", viewProjection);
    lines.set("uCenter", layout.center);
    lines.set("uRadius", layout.spacing * float(layout.halfCount));
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);  // the floor never hides what stands on it
    glBindVertexArray(vao_);
    glDrawArrays(GL_LINES, 0, vertexCount_);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

}  // namespace marionette::render
