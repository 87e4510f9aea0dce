#include "render/character_buffers.hpp"

#include <epoxy/gl.h>

#include "core/rig/mesh.hpp"
#include "core/skinning/cor_centers.hpp"
#include "core/rig/uv_seams.hpp"

namespace marionette::render {

namespace {
unsigned makeBuffer(GLenum target, const void* data, std::size_t bytes, GLenum usage) {
    unsigned buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(target, buffer);
    glBufferData(target, GLsizeiptr(bytes), data, usage);
    return buffer;
}

unsigned makeTextureBuffer(unsigned buffer, GLenum format) {
    unsigned texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_BUFFER, texture);
    glTexBuffer(GL_TEXTURE_BUFFER, format, buffer);
    return texture;
}

// The parts as index ranges, and one more for the triangles no part covers.
std::vector<DrawRange> drawRanges(const Mesh& mesh) {
    std::vector<DrawRange> out;
    const auto n = std::uint32_t(mesh.triangles.size());
    std::vector<char> covered(n, 0);
    bool gaps = mesh.parts.empty();
    for (const MeshPart& p : mesh.parts) {
        const std::uint32_t first = std::min(p.firstTriangle, n), count = std::min(p.triangleCount, n - first);
        if (count == 0) continue;
        out.push_back({int(first) * 3, int(count) * 3, p.material});
        std::fill(covered.begin() + first, covered.begin() + first + count, 1);
    }
    for (std::uint32_t t = 0; t < n && !gaps; ++t) gaps = !covered[t];
    if (gaps && mesh.parts.empty()) out.push_back({0, int(n) * 3, -1});
    else if (gaps)  // rare: parts with holes between them; draw every uncovered run
        for (std::uint32_t t = 0; t < n;) {
            if (covered[t]) {
                ++t;
                continue;
            }
            std::uint32_t end = t;
            while (end < n && !covered[end]) ++end;
            out.push_back({int(t) * 3, int(end - t) * 3, -1});
            t = end;
        }
    return out;
}
}  // namespace

CharacterBuffers::CharacterBuffers(const Character& c)
    : vertexCount_(c.mesh.vertexCount()), indexCount_(c.mesh.triangleCount() * 3) {
    const SplitMesh split = splitAtUvSeams(c.mesh);
    if (!split.identity())
        copyOf_.assign(split.vertex.begin() + vertexCount_, split.vertex.end());
    ranges_ = drawRanges(c.mesh);
    const std::size_t gpuVertices = std::size_t(vertexCount_) + copyOf_.size();

    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    std::vector<Vec3> normals;
    vertexNormals(c.mesh.positions, c.mesh.triangles, normals);
    const std::size_t vec3Bytes = gpuVertices * sizeof(Vec3);
    bindPositions_ = makeBuffer(GL_ARRAY_BUFFER, gathered(c.mesh.positions).data(), vec3Bytes, GL_STATIC_DRAW);
    bindNormals_ = makeBuffer(GL_ARRAY_BUFFER, gathered(normals).data(), vec3Bytes, GL_STATIC_DRAW);
    posedPositions_ = makeBuffer(GL_ARRAY_BUFFER, nullptr, vec3Bytes, GL_STREAM_DRAW);
    posedNormals_ = makeBuffer(GL_ARRAY_BUFFER, nullptr, vec3Bytes, GL_STREAM_DRAW);
    colors_ = makeBuffer(GL_ARRAY_BUFFER, nullptr, vec3Bytes, GL_STATIC_DRAW);
    pointAttribute(colors_, 2);

    // Texture coordinates, with v flipped here once: images are stored top row first, and
    // Marionette's v points up.
    std::vector<Vec2> uvs(gpuVertices, Vec2::Zero());
    if (!split.identity()) {
        for (std::size_t v = 0; v < uvs.size(); ++v) uvs[v] = split.uvs[v];
    } else if (c.mesh.uvs.size() == c.mesh.positions.size()) {
        uvs = c.mesh.uvs;
    }
    for (Vec2& uv : uvs) uv.y() = 1.0f - uv.y();
    uvs_ = makeBuffer(GL_ARRAY_BUFFER, uvs.data(), uvs.size() * sizeof(Vec2), GL_STATIC_DRAW);
    glEnableVertexAttribArray(5);
    glVertexAttribPointer(5, 2, GL_FLOAT, GL_FALSE, sizeof(Vec2), nullptr);

    // Each vertex's (first entry, count) in the compressed rows.
    const SkinWeights& w = c.weights;
    std::vector<std::uint32_t> ranges(gpuVertices * 2, 0);
    if (w.vertexCount() == vertexCount_)
        for (std::size_t v = 0; v < gpuVertices; ++v) {
            const std::size_t row = v < std::size_t(vertexCount_) ? v : copyOf_[v - std::size_t(vertexCount_)];
            ranges[2 * v] = w.offsets[row];
            ranges[2 * v + 1] = w.offsets[row + 1] - w.offsets[row];
        }
    influences_ = makeBuffer(GL_ARRAY_BUFFER, ranges.data(), ranges.size() * sizeof(std::uint32_t), GL_STATIC_DRAW);
    glEnableVertexAttribArray(3);
    glVertexAttribIPointer(3, 2, GL_UNSIGNED_INT, 0, nullptr);

    const std::vector<Triangle>& triangles = split.identity() ? c.mesh.triangles : split.triangles;
    indexBuffer_ = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, triangles.data(), triangles.size() * sizeof(Triangle), GL_STATIC_DRAW);
    glBindVertexArray(0);

    // A texture buffer may not be empty-sized on every driver: give each at least one entry.
    std::vector<std::uint32_t> joints = w.joints;
    std::vector<float> weights = w.weights;
    if (joints.empty()) joints.push_back(0), weights.push_back(0.0f);
    jointsBuffer_ = makeBuffer(GL_TEXTURE_BUFFER, joints.data(), joints.size() * sizeof(std::uint32_t), GL_STATIC_DRAW);
    weightsBuffer_ = makeBuffer(GL_TEXTURE_BUFFER, weights.data(), weights.size() * sizeof(float), GL_STATIC_DRAW);
    const std::size_t jointTexels = std::size_t(std::max(c.skeleton.size(), 1)) * std::size_t(maxTexelsPerJoint());
    GLint maxTexels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
    gpuSkinnable_ = joints.size() <= std::size_t(maxTexels) && jointTexels <= std::size_t(maxTexels);
    jointDataBuffer_ = makeBuffer(GL_TEXTURE_BUFFER, nullptr, jointTexels * 4 * sizeof(float), GL_STREAM_DRAW);
    jointsTexture_ = makeTextureBuffer(jointsBuffer_, GL_R32UI);
    weightsTexture_ = makeTextureBuffer(weightsBuffer_, GL_R32F);
    jointDataTexture_ = makeTextureBuffer(jointDataBuffer_, GL_RGBA32F);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
}

CharacterBuffers::~CharacterBuffers() {
    const unsigned textures[] = {jointsTexture_, weightsTexture_, jointDataTexture_};
    glDeleteTextures(GLsizei(std::size(textures)), textures);
    const unsigned buffers[] = {indexBuffer_,   bindPositions_, bindNormals_,   posedPositions_,
                                posedNormals_,  colors_,        influences_,    uvs_,
                                jointsBuffer_,  weightsBuffer_, jointDataBuffer_, centers_};
    glDeleteBuffers(GLsizei(std::size(buffers)), buffers);
    glDeleteVertexArrays(1, &vao_);
}

const std::vector<Vec3>& CharacterBuffers::gathered(const std::vector<Vec3>& perVertex) const {
    if (copyOf_.empty()) return perVertex;
    gatherScratch_.resize(perVertex.size() + copyOf_.size());
    std::copy(perVertex.begin(), perVertex.end(), gatherScratch_.begin());
    for (std::size_t k = 0; k < copyOf_.size(); ++k) gatherScratch_[perVertex.size() + k] = perVertex[copyOf_[k]];
    return gatherScratch_;
}

void CharacterBuffers::pointAttribute(unsigned buffer, int location) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glEnableVertexAttribArray(GLuint(location));
    glVertexAttribPointer(GLuint(location), 3, GL_FLOAT, GL_FALSE, sizeof(Vec3), nullptr);
}

void CharacterBuffers::useSkinnedPositions(const std::vector<Vec3>& positions, const std::vector<Vec3>* normals) {
    glBindVertexArray(vao_);
    const std::vector<Vec3>& p = gathered(positions);
    const auto bytes = GLsizeiptr(p.size() * sizeof(Vec3));
    glBindBuffer(GL_ARRAY_BUFFER, posedPositions_);
    glBufferData(GL_ARRAY_BUFFER, bytes, nullptr, GL_STREAM_DRAW);  // orphan: no wait on the last frame
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, p.data());
    pointAttribute(posedPositions_, 0);
    if (normals) {
        glBindBuffer(GL_ARRAY_BUFFER, posedNormals_);
        glBufferData(GL_ARRAY_BUFFER, bytes, gathered(*normals).data(), GL_STREAM_DRAW);
        pointAttribute(posedNormals_, 1);
    } else {
        glDisableVertexAttribArray(1);  // flat shading makes its normals per face
    }
    glBindVertexArray(0);
}

void CharacterBuffers::useRestPositions(const Character& character, std::span<const Affine> skinTransforms,
                                        const GpuSkinningVariant& variant) {
    glBindVertexArray(vao_);
    pointAttribute(bindPositions_, 0);
    pointAttribute(bindNormals_, 1);
    if (variant.vertexCenters && centers_ == 0) {
        // One center per GPU vertex: the copies made at UV seams take their original's.
        const std::vector<Vec3>& centers = gathered(corData(character)->centers.centers);
        centers_ = makeBuffer(GL_ARRAY_BUFFER, centers.data(), centers.size() * sizeof(Vec3), GL_STATIC_DRAW);
        pointAttribute(centers_, 4);
    }
    glBindVertexArray(0);
    variant.jointTexels(skinTransforms, texels_);
    // New storage each frame, as for the CPU-skinned positions: no wait on a frame that still reads
    // the old joints. (Writing into the old storage also crashed Mesa's no-op driver, bench --noop.)
    glBindBuffer(GL_TEXTURE_BUFFER, jointDataBuffer_);
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(texels_.size() * sizeof(float)), texels_.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void CharacterBuffers::useColors(const ColorModeInfo& mode, const ColorInput& input, std::uint64_t poseKey,
                                 const void* poseSource) {
    if (haveColors_ && &mode == colorMode_ && input.heatJoint == colorJoint_ && input.plain == plainColor_ &&
        (!mode.dependsOnPose || (poseKey == colorPose_ && poseSource == colorPoseSource_)))
        return;
    mode.colors(input, colorScratch_);
    const std::vector<Vec3>& colors = gathered(colorScratch_);
    glBindBuffer(GL_ARRAY_BUFFER, colors_);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(colors.size() * sizeof(Vec3)), colors.data());
    haveColors_ = true;
    colorMode_ = &mode;
    colorJoint_ = input.heatJoint;
    plainColor_ = input.plain;
    colorPose_ = poseKey;
    colorPoseSource_ = poseSource;
}

void CharacterBuffers::bindTextures() const {
    const std::pair<int, unsigned> units[] = {
        {kUnitJoints, jointsTexture_}, {kUnitWeights, weightsTexture_}, {kUnitJointData, jointDataTexture_}};
    for (const auto& [unit, texture] : units) {
        glActiveTexture(GLenum(GL_TEXTURE0 + unit));
        glBindTexture(GL_TEXTURE_BUFFER, texture);
    }
    glActiveTexture(GL_TEXTURE0);
}

void CharacterBuffers::drawTriangles() const {
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

void CharacterBuffers::drawRange(const DrawRange& range) const {
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, range.indexCount, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(std::uintptr_t(range.firstIndex) * sizeof(std::uint32_t)));
    glBindVertexArray(0);
}

void CharacterBuffers::drawPoints() const {
    glBindVertexArray(vao_);
    glDrawArrays(GL_POINTS, 0, vertexCount_);  // the mesh's own vertices: the first ones
    glBindVertexArray(0);
}

}  // namespace marionette::render
