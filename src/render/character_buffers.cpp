#include "render/character_buffers.hpp"

#include <epoxy/gl.h>

#include "core/rig/mesh.hpp"
#include "core/skinning/cor_centers.hpp"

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
}  // namespace

CharacterBuffers::CharacterBuffers(const Character& c)
    : vertexCount_(c.mesh.vertexCount()), indexCount_(c.mesh.triangleCount() * 3) {
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    const auto& positions = c.mesh.positions;
    std::vector<Vec3> normals;
    vertexNormals(positions, c.mesh.triangles, normals);
    const std::size_t vec3Bytes = positions.size() * sizeof(Vec3);
    bindPositions_ = makeBuffer(GL_ARRAY_BUFFER, positions.data(), vec3Bytes, GL_STATIC_DRAW);
    bindNormals_ = makeBuffer(GL_ARRAY_BUFFER, normals.data(), vec3Bytes, GL_STATIC_DRAW);
    posedPositions_ = makeBuffer(GL_ARRAY_BUFFER, nullptr, vec3Bytes, GL_STREAM_DRAW);
    posedNormals_ = makeBuffer(GL_ARRAY_BUFFER, nullptr, vec3Bytes, GL_STREAM_DRAW);
    colors_ = makeBuffer(GL_ARRAY_BUFFER, nullptr, vec3Bytes, GL_STATIC_DRAW);
    pointAttribute(colors_, 2);

    // Each vertex's (first entry, count) in the compressed rows.
    const SkinWeights& w = c.weights;
    std::vector<std::uint32_t> ranges(std::size_t(vertexCount_) * 2, 0);
    if (w.vertexCount() == vertexCount_)
        for (int v = 0; v < vertexCount_; ++v) {
            ranges[2 * v] = w.offsets[v];
            ranges[2 * v + 1] = w.offsets[v + 1] - w.offsets[v];
        }
    influences_ = makeBuffer(GL_ARRAY_BUFFER, ranges.data(), ranges.size() * sizeof(std::uint32_t), GL_STATIC_DRAW);
    glEnableVertexAttribArray(3);
    glVertexAttribIPointer(3, 2, GL_UNSIGNED_INT, 0, nullptr);

    indexBuffer_ = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, c.mesh.triangles.data(),
                              c.mesh.triangles.size() * sizeof(Triangle), GL_STATIC_DRAW);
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
                                posedNormals_,  colors_,        influences_,    jointsBuffer_,
                                weightsBuffer_, jointDataBuffer_, centers_};
    glDeleteBuffers(GLsizei(std::size(buffers)), buffers);
    glDeleteVertexArrays(1, &vao_);
}

void CharacterBuffers::pointAttribute(unsigned buffer, int location) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glEnableVertexAttribArray(GLuint(location));
    glVertexAttribPointer(GLuint(location), 3, GL_FLOAT, GL_FALSE, sizeof(Vec3), nullptr);
}

void CharacterBuffers::useSkinnedPositions(const std::vector<Vec3>& positions, const std::vector<Vec3>* normals) {
    glBindVertexArray(vao_);
    const auto bytes = GLsizeiptr(std::size_t(vertexCount_) * sizeof(Vec3));
    glBindBuffer(GL_ARRAY_BUFFER, posedPositions_);
    glBufferData(GL_ARRAY_BUFFER, bytes, nullptr, GL_STREAM_DRAW);  // orphan: no wait on the last frame
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, positions.data());
    pointAttribute(posedPositions_, 0);
    if (normals) {
        glBindBuffer(GL_ARRAY_BUFFER, posedNormals_);
        glBufferData(GL_ARRAY_BUFFER, bytes, normals->data(), GL_STREAM_DRAW);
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
        const std::vector<Vec3>& centers = corData(character)->centers.centers;
        centers_ = makeBuffer(GL_ARRAY_BUFFER, centers.data(), centers.size() * sizeof(Vec3), GL_STATIC_DRAW);
        pointAttribute(centers_, 4);
    }
    glBindVertexArray(0);
    variant.jointTexels(skinTransforms, texels_);
    glBindBuffer(GL_TEXTURE_BUFFER, jointDataBuffer_);
    glBufferSubData(GL_TEXTURE_BUFFER, 0, GLsizeiptr(texels_.size() * sizeof(float)), texels_.data());
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void CharacterBuffers::useColors(const ColorModeInfo& mode, const ColorInput& input, std::uint64_t poseKey,
                                 const void* poseSource) {
    if (haveColors_ && &mode == colorMode_ && input.heatJoint == colorJoint_ && input.plain == plainColor_ &&
        (!mode.dependsOnPose || (poseKey == colorPose_ && poseSource == colorPoseSource_)))
        return;
    mode.colors(input, colorScratch_);
    glBindBuffer(GL_ARRAY_BUFFER, colors_);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(colorScratch_.size() * sizeof(Vec3)), colorScratch_.data());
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

void CharacterBuffers::drawPoints() const {
    glBindVertexArray(vao_);
    glDrawArrays(GL_POINTS, 0, vertexCount_);
    glBindVertexArray(0);
}

}  // namespace marionette::render
