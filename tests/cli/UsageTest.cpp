// usageMessage on its own: each CLI11 error type worded from the parser's
// state, including the kinds skeleton-cli's string options cannot raise.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/Usage.h"

namespace {

// Parses `words` (after the program's name) with `app` and returns the
// message of the error it raises, or "no error".
std::string messageFor(CLI::App& app, std::vector<const char*> words) {
    words.insert(words.begin(), "skeleton-cli");
    try {
        app.parse(static_cast<int>(words.size()), words.data());
    } catch (const CLI::ParseError& e) {
        return skel::cli::usageMessage(e, app, static_cast<int>(words.size()), words.data());
    }
    return "no error";
}

struct Program {
    CLI::App app;
    CLI::App* run = app.add_subcommand("run");
    CLI::App* stop = app.add_subcommand("stop");
    std::string file, name;
    int count = 0, index = 0;
    double scale = 1.0;
    Program() {
        app.require_subcommand(1);
        run->add_option("FILE", file);
        run->add_option("--name", name);
        run->add_option("--count", count)->check(CLI::Range(1, 9));
        run->add_option("--index", index)->check(CLI::NonNegativeNumber);
        run->add_option("--scale", scale);
    }
};

}  // namespace

TEST(CliUsageMessage, NamesWhatTheParserHolds) {
    const std::pair<std::vector<const char*>, std::string> cases[] = {
        {{}, "a command is required: run or stop"},
        {{"walk"}, "unknown command 'walk': expected run or stop"},
        {{"run", "a", "b", "c"}, "unexpected arguments 'b c'"},
        {{"run", "--", "a", "b"}, "unexpected argument 'b'"},
        {{"run", "--bogus", "a"}, "unexpected argument '--bogus'"},
        {{"run", "--name", "a", "--name", "b"}, "--name is given 2 times: give it once"},
        {{"run", "--name"}, "--name needs a value"},
        {{"run", "--name="}, "--name needs a value"},
        {{"run", "--count", "x"}, "--count does not take 'x': it takes a whole number in [1 - 9]"},
        {{"run", "--count=12"}, "--count does not take '12': it takes a whole number in [1 - 9]"},
        {{"run", "--index", "-1"}, "--index does not take '-1': it takes a whole number >= 0"},
        {{"run", "--scale", "big"}, "--scale does not take 'big': it takes a number"},
        {{"run", "--name", "a"}, "no error"},
    };
    for (const auto& [words, message] : cases) {
        Program p;
        EXPECT_EQ(messageFor(p.app, words), message) << (words.empty() ? "" : words.back());
    }
}

TEST(CliUsageMessage, RequiredNeedsAndExcludes) {
    Program p;
    CLI::Option* first = p.stop->add_option("--first");
    CLI::Option* second = p.stop->add_option("--second");
    p.stop->add_option("--id")->required();
    first->needs(second);
    EXPECT_EQ(messageFor(p.app, {"stop"}), "--id is required");
    EXPECT_EQ(messageFor(p.app, {"stop", "--id", "1", "--first", "x"}),
              "an option is given without the one it needs");
    Program q;
    q.stop->add_option("--first")->excludes(q.stop->add_option("--second"));
    EXPECT_EQ(messageFor(q.app, {"stop", "--first", "x", "--second", "y"}),
              "options are given together that exclude each other");
}

// A required option missing because another took its name as a value, and
// unknown words, which CLI11 finds only after the required ones, come first.
TEST(CliUsageMessage, RequiredSaysWhyItIsMissing) {
    const std::pair<std::vector<const char*>, std::string> cases[] = {
        {{"make", "--each", "-o", "out", "a"},
         "--output is required: '-o' was read as a value of --each (give -o before --each)"},
        {{"make", "--bogus"}, "unexpected argument '--bogus'"},
        {{"make", "a"}, "--output is required"},
        {{"make", "-o", "out", "--each", "a", "b"}, "no error"},
    };
    for (const auto& [words, message] : cases) {
        CLI::App app;
        CLI::App* make = app.add_subcommand("make");
        std::string out;
        std::vector<std::string> each, files;
        make->add_option("FILE", files);
        make->add_option("-o,--output", out)->required();
        make->add_option("--each", each)->expected(1, CLI::detail::expected_max_vector_size);
        EXPECT_EQ(messageFor(app, words), message) << words.back();
    }
}
