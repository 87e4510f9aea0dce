// Small indexed meshes with normals for the skeleton view and the axes (internal).
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.hpp"

namespace marionette::render {

struct PrimitiveMesh {
    std::vector<Vec3> positions, normals;
    std::vector<std::uint32_t> indices;
};

// The unit cube [-0.5, 0.5]^3, four vertices a face so each face has its own normal.
PrimitiveMesh unitCube();
// The unit sphere, `slices` around and `stacks` from pole to pole.
PrimitiveMesh unitSphere(int slices = 24, int stacks = 16);

// A PrimitiveMesh in GL buffers: positions at attribute 0, normals at attribute 1.
class GpuPrimitive {
public:
    explicit GpuPrimitive(const PrimitiveMesh& mesh);
    ~GpuPrimitive();
    GpuPrimitive(const GpuPrimitive&) = delete;
    GpuPrimitive& operator=(const GpuPrimitive&) = delete;
    void draw() const;

private:
    unsigned vao_ = 0, vertexBuffer_ = 0, indexBuffer_ = 0;
    int indexCount_ = 0;
};

}  // namespace marionette::render
