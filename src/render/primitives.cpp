#include "render/primitives.hpp"

#include <cmath>
#include <epoxy/gl.h>

namespace marionette::render {

PrimitiveMesh unitCube() {
    PrimitiveMesh m;
    for (int axis = 0; axis < 3; ++axis) {
        for (float side : {-1.0f, 1.0f}) {
            Vec3 n = Vec3::Zero();
            n[axis] = side;
            // Two axes spanning the face, ordered so the corners wind counter-clockwise seen from outside.
            Vec3 u = Vec3::Zero(), v = Vec3::Zero();
            u[(axis + 1) % 3] = 1.0f;
            v[(axis + 2) % 3] = side;
            const auto first = std::uint32_t(m.positions.size());
            for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
                m.positions.push_back(0.5f * (n + float(a) * u + float(b) * v));
                m.normals.push_back(n);
            }
            for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(first + k);
        }
    }
    return m;
}

PrimitiveMesh unitSphere(int slices, int stacks) {
    PrimitiveMesh m;
    const float pi = 3.14159265f;
    for (int i = 0; i <= stacks; ++i) {
        const float polar = pi * float(i) / float(stacks);
        for (int j = 0; j <= slices; ++j) {
            const float azimuth = 2.0f * pi * float(j) / float(slices);
            const Vec3 p(std::sin(polar) * std::cos(azimuth), std::cos(polar), std::sin(polar) * std::sin(azimuth));
            m.positions.push_back(p);
            m.normals.push_back(p);
        }
    }
    const auto row = std::uint32_t(slices + 1);
    for (std::uint32_t i = 0; i < std::uint32_t(stacks); ++i) {
        for (std::uint32_t j = 0; j < std::uint32_t(slices); ++j) {
            const std::uint32_t a = i * row + j, b = a + row;
            for (std::uint32_t k : {a, a + 1, b, a + 1, b + 1, b}) m.indices.push_back(k);
        }
    }
    return m;
}

GpuPrimitive::GpuPrimitive(const PrimitiveMesh& mesh) : indexCount_(int(mesh.indices.size())) {
    std::vector<float> interleaved;
    interleaved.reserve(mesh.positions.size() * 6);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        for (const Vec3* v : {&mesh.positions[i], &mesh.normals[i]}) interleaved.insert(interleaved.end(), v->data(), v->data() + 3);
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &vertexBuffer_);
    glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(interleaved.size() * sizeof(float)), interleaved.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glGenBuffers(1, &indexBuffer_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
                 GL_STATIC_DRAW);
    glBindVertexArray(0);
}

GpuPrimitive::~GpuPrimitive() {
    glDeleteBuffers(1, &vertexBuffer_);
    glDeleteBuffers(1, &indexBuffer_);
    glDeleteVertexArrays(1, &vao_);
}

void GpuPrimitive::draw() const {
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace marionette::render
