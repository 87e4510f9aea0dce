#include "core/matrix_stack.hpp"

#include <cassert>

namespace marionette {

namespace {
const Mat4 kIdentity = Mat4::Identity();
}

void MatrixStack::push(const Mat4& m) {
    if (stack_.empty()) {
        stack_.push_back(m);
    } else {
        const Mat4 product = stack_.back() * m;  // copy first: push_back may reallocate
        stack_.push_back(product);
    }
}

void MatrixStack::pop() {
    assert(!stack_.empty() && "MatrixStack::pop on an empty stack");
    if (!stack_.empty()) stack_.pop_back();
}

const Mat4& MatrixStack::top() const { return stack_.empty() ? kIdentity : stack_.back(); }

}  // namespace marionette
