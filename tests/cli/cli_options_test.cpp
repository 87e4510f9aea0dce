// The command line's shared options, in process: --method's choices are the method table's
// ids on every command that takes it, and MODEL goes through the format registry.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/commands.hpp"
#include "cli/option_values.hpp"
#include "core/skinning/skinning_method.hpp"
#include "test_support.hpp"

using namespace marionette;

namespace {

std::unique_ptr<CLI::App> makeApp() {
    auto app = std::make_unique<CLI::App>("marionette", "marionette");
    app->require_subcommand(0, 1);
    for (const auto& command : cli::subcommands()) command.add(*app);
    return app;
}

std::string joinedIds() {
    std::string s;
    for (const SkinningMethod* m : skinningMethods()) s += std::string(s.empty() ? "" : ",") + m->id;
    return "{" + s + "}";
}

}  // namespace

TEST(CliOptions, MethodChoicesAreTheTablesIds) {
    const auto app = makeApp();
    std::vector<CLI::App*> withMethod;
    for (CLI::App* sub : app->get_subcommands({})) {
        for (CLI::App* cmd : {sub}) {
            std::vector<CLI::App*> all{cmd};
            for (CLI::App* nested : cmd->get_subcommands({})) all.push_back(nested);
            for (CLI::App* c : all)
                if (c->get_option_no_throw("--method")) withMethod.push_back(c);
        }
    }
    ASSERT_GE(withMethod.size(), 3u);  // pose, render, bench skin at least
    for (CLI::App* c : withMethod) {
        const std::string help = c->help();
        EXPECT_NE(help.find(joinedIds()), std::string::npos) << c->get_name() << ":\n" << help;
    }
}

TEST(CliOptions, EveryTableMethodPosesAndOthersAreRefused) {
    const auto out = (std::filesystem::temp_directory_path() / "marionette_cli_options.obj").string();
    for (const SkinningMethod* m : skinningMethods()) {
        const auto app = makeApp();
        std::vector<std::string> args{"marionette", "pose", "lamp", "--method", m->id, "-o", out};
        std::vector<const char*> argv;
        for (const auto& a : args) argv.push_back(a.c_str());
        EXPECT_NO_THROW(app->parse(int(argv.size()), argv.data())) << m->id;
        EXPECT_TRUE(std::filesystem::exists(out)) << m->id;
        std::filesystem::remove(out);
    }
    const auto app = makeApp();
    const char* argv[] = {"marionette", "pose", "lamp", "--method", "not-a-method", "-o", out.c_str()};
    EXPECT_THROW(app->parse(7, argv), CLI::ValidationError);
    EXPECT_FALSE(std::filesystem::exists(out));
}

// The structured option values: strict, so that a typo is refused, not half read.
TEST(CliOptions, ImageSizesAreTwoWholeNumbersAroundAnX) {
    const auto size = cli::parseImageSize("640x480");
    ASSERT_TRUE(size);
    EXPECT_EQ(size->width, 640);
    EXPECT_EQ(size->height, 480);
    EXPECT_TRUE(cli::parseImageSize("640X480"));
    for (const char* bad : {"12x", "x480", "640x480x2", "640x+480", " 640x480", "640x480 ", "640*480", "6.4x480", ""})
        EXPECT_FALSE(cli::parseImageSize(bad)) << "'" << bad << "'";
}

TEST(CliOptions, NumberListsHaveNoEmptyFields) {
    const auto v = cli::parseNumberList("10,-2.5,3e1");
    ASSERT_TRUE(v);
    EXPECT_EQ(*v, (std::vector<float>{10.0f, -2.5f, 30.0f}));
    for (const char* bad : {"1,,2", "1,2,", ",1", "", "1, 2", "1,nan", "1,inf", "a,b"})
        EXPECT_FALSE(cli::parseNumberList(bad)) << "'" << bad << "'";
}
