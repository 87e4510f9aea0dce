#include "render/gl_program.hpp"

#include <epoxy/gl.h>
#include <stdexcept>

namespace marionette::render {

namespace {
unsigned compile(const std::string& program, GLenum stage, const char* source) {
    const unsigned shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        throw std::runtime_error("renderer: shader '" + program + "' does not compile: " + log);
    }
    return shader;
}
}  // namespace

GlProgram::GlProgram(const std::string& name, const ShaderSources& sources) {
    program_ = glCreateProgram();
    std::vector<unsigned> shaders;
    try {
        shaders.push_back(compile(name, GL_VERTEX_SHADER, sources.vertex));
        if (sources.geometry) shaders.push_back(compile(name, GL_GEOMETRY_SHADER, sources.geometry));
        if (sources.fragment) shaders.push_back(compile(name, GL_FRAGMENT_SHADER, sources.fragment));
    } catch (...) {
        for (unsigned s : shaders) glDeleteShader(s);
        glDeleteProgram(program_);
        throw;
    }
    for (unsigned s : shaders) glAttachShader(program_, s);
    if (!sources.feedbackVaryings.empty())
        glTransformFeedbackVaryings(program_, GLsizei(sources.feedbackVaryings.size()),
                                    sources.feedbackVaryings.data(), GL_INTERLEAVED_ATTRIBS);
    glLinkProgram(program_);
    for (unsigned s : shaders) glDeleteShader(s);  // the program keeps them while it lives
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetProgramInfoLog(program_, sizeof log, nullptr, log);
        glDeleteProgram(program_);
        throw std::runtime_error("renderer: shader '" + name + "' does not link: " + log);
    }
}

GlProgram::~GlProgram() { glDeleteProgram(program_); }

void GlProgram::use() const { glUseProgram(program_); }

int GlProgram::location(const char* name) {
    auto it = locations_.find(name);
    if (it == locations_.end()) it = locations_.emplace(name, glGetUniformLocation(program_, name)).first;
    return it->second;
}

void GlProgram::set(const char* name, int value) { glUniform1i(location(name), value); }
void GlProgram::set(const char* name, float value) { glUniform1f(location(name), value); }
void GlProgram::set(const char* name, const Vec3& value) { glUniform3fv(location(name), 1, value.data()); }
void GlProgram::set(const char* name, const Vec4& value) { glUniform4fv(location(name), 1, value.data()); }
// Eigen is column-major, as GL expects: no transpose.
void GlProgram::set(const char* name, const Mat3& value) { glUniformMatrix3fv(location(name), 1, GL_FALSE, value.data()); }
void GlProgram::set(const char* name, const Mat4& value) { glUniformMatrix4fv(location(name), 1, GL_FALSE, value.data()); }

}  // namespace marionette::render
