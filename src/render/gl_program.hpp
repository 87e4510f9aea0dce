// A linked GLSL program and its uniforms (internal to the renderer).
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "core/math.hpp"

namespace marionette::render {

struct ShaderSources {
    const char* vertex = nullptr;
    const char* geometry = nullptr;  // optional
    const char* fragment = nullptr;  // optional: a transform feedback program has none
    std::vector<const char*> feedbackVaryings;  // captured interleaved when given
};

class GlProgram {
public:
    // Compiles and links; throws std::runtime_error with the driver's log when that fails.
    GlProgram(const std::string& name, const ShaderSources& sources);
    ~GlProgram();
    GlProgram(const GlProgram&) = delete;
    GlProgram& operator=(const GlProgram&) = delete;

    void use() const;
    unsigned id() const { return program_; }

    // Setters for the program in use; a uniform the compiler optimized away is ignored.
    void set(const char* name, int value);
    void set(const char* name, float value);
    void set(const char* name, const Vec3& value);
    void set(const char* name, const Vec4& value);
    void set(const char* name, const Mat3& value);
    void set(const char* name, const Mat4& value);

private:
    int location(const char* name);
    unsigned program_ = 0;
    std::unordered_map<std::string, int> locations_;
};

}  // namespace marionette::render
