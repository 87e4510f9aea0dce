// The assignment's matrix stack: the one tool for every hierarchical walk.
//
// push(M) multiplies M onto the current top (top' = top * M) and pushes the product;
// pop() removes the top; top() is the identity when the stack is empty. Forward
// kinematics pushes each joint's local transform on the way down the tree and pops it on
// the way up; the renderer pushes the camera first and then does the same.
#pragma once

#include <cstddef>
#include <vector>

#include "core/math.hpp"

namespace marionette {

class MatrixStack {
public:
    void push(const Mat4& m);
    void push(const Affine& m) { push(m.matrix()); }
    // Popping an empty stack is a programming error (asserted); in release it is ignored.
    void pop();
    const Mat4& top() const;
    std::size_t depth() const { return stack_.size(); }
    void clear() { stack_.clear(); }
    // Reserving up front keeps deep walks (a 200,000-joint chain) from reallocating.
    void reserve(std::size_t n) { stack_.reserve(n); }

private:
    std::vector<Mat4, Eigen::aligned_allocator<Mat4>> stack_;
};

}  // namespace marionette
