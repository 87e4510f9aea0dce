// A GoogleTest fixture for pixel tests: one offscreen GL context and one renderer, made
// once for the whole suite (EGL setup and shader compiles are the slow part) and shared by
// its tests. Suites derive from it and add their own helpers; link marionette_render.
#pragma once

#include <gtest/gtest.h>

#include "render/offscreen_context.hpp"
#include "render/renderer.hpp"

namespace marionette::render {

class RenderTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        context_ = new OffscreenContext();
        renderer_ = new Renderer();
    }
    static void TearDownTestSuite() {
        delete renderer_;
        delete context_;
        renderer_ = nullptr;
        context_ = nullptr;
    }

    static inline OffscreenContext* context_ = nullptr;
    static inline Renderer* renderer_ = nullptr;
};

}  // namespace marionette::render
