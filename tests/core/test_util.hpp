#pragma once

#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"

// Runs f, expects an InputError at `line` (0: whole file) whose message contains `needle`.
template <class F>
void expectInputError(F&& f, int line, const std::string& needle) {
    try {
        f();
        ADD_FAILURE() << "expected an InputError containing '" << needle << "'";
    } catch (const marionette::InputError& e) {
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

inline std::string courseModel(int n) { return std::string(MARIONETTE_COURSE_DATA) + "/Model" + std::to_string(n); }
