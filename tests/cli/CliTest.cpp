// skeleton-cli end to end: the real binary, its output, messages and exit codes.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "ImageCompare.h"
#include "TestUtil.h"
#include "skeleton/SkeletalModel.h"

namespace {

struct CliRun {
    int status = -1;
    std::string out;  // stdout
    std::string err;  // stderr
};

// Runs skeleton-cli with `args` (already shell-quoted where needed), with
// `env` (NAME=value ...) set for it.
CliRun cli(const std::string& args, const std::string& env = "") {
    const std::string errPath = skeltest::tmpPath("cli-stderr.txt");
    const std::string cmd =
        (env.empty() ? "" : "env " + env + " ") + SKELETON_CLI + " " + args + " 2>" + errPath;
    CliRun r;
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) {
        return r;
    }
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) {
        r.out.append(buf.data(), n);
    }
    const int st = ::pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r.err = skeltest::readAll(errPath);
    return r;
}

}  // namespace

TEST(CliCheck, PrintsASummaryLine) {
    const std::string path = skeltest::dataPath("human.skel");
    const CliRun r = cli("check " + path);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, path + ": 13 joints, 12 bones, depth 5, root joint 0\n");
}

TEST(CliCheck, DefaultsToTheBuiltInFigure) {
    const CliRun r = cli("check");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "<built-in human.skel>: 13 joints, 12 bones, depth 5, root joint 0\n");
}

TEST(CliCheck, CountsInTheSingular) {
    const std::string one = skeltest::writeTmp("one.skel", "0 0 0 -1\n");
    const std::string two = skeltest::writeTmp("two.skel", "0 0 0 -1\n0 1 0 0\n");
    const CliRun r1 = cli("check " + one);
    const CliRun r2 = cli("check " + two);
    EXPECT_EQ(r1.status, 0) << r1.err;
    EXPECT_EQ(r2.status, 0) << r2.err;
    EXPECT_EQ(r1.out, one + ": 1 joint, 0 bones, depth 0, root joint 0\n");
    EXPECT_EQ(r2.out, two + ": 2 joints, 1 bone, depth 1, root joint 0\n");
}

// OSMesa (and the libLLVM it brings, ~60 ms of loading) is opened only to
// draw. The dynamic loader says what it opens under LD_DEBUG=files.
TEST(Cli, OnlyRenderLoadsOsmesa) {
    const std::string png = skeltest::tmpPath("osmesa.png");
    const CliRun check = cli("check", "LD_DEBUG=files");
    const CliRun dump = cli("dump", "LD_DEBUG=files");
    const CliRun render = cli("render -o " + png, "LD_DEBUG=files");
    ASSERT_EQ(check.status, 0) << check.err;
    ASSERT_EQ(dump.status, 0) << dump.err;
    ASSERT_EQ(render.status, 0) << render.err;
    EXPECT_EQ(check.err.find("libOSMesa"), std::string::npos) << check.err;
    EXPECT_EQ(dump.err.find("libOSMesa"), std::string::npos) << dump.err;
    EXPECT_NE(render.err.find("libOSMesa"), std::string::npos) << "the loader's log is read";
}

TEST(CliCheck, BadFileIsExitOneWithFileAndLine) {
    const std::string path = skeltest::writeTmp("cli-bad.skel", "0 0 0 -1\n0 0 abc 0\n");
    const CliRun r = cli("check " + path);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, path + ":2: error: field 3 (tz) 'abc' is not a number\n");
    EXPECT_EQ(r.out, "");
    const CliRun missing = cli("check " + skeltest::tmpPath("nope.skel"));
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.err.find("nope.skel: error: cannot open file"), std::string::npos);
}

TEST(CliUsage, HelpAndUsageErrors) {
    for (const char* args : {"--help", "check --help", "dump --help"}) {
        const CliRun r = cli(args);
        EXPECT_EQ(r.status, 0) << args;
        EXPECT_NE(r.out.find("Usage"), std::string::npos) << args << ": " << r.out;
    }
    for (const char* args : {"", "frobnicate", "check --bogus", "dump --pose", "check a b"}) {
        const CliRun r = cli(args);
        EXPECT_EQ(r.status, 2) << "'" << args << "'";
        EXPECT_NE((r.out + r.err).find("Usage"), std::string::npos) << args;
    }
}

TEST(CliDump, JsonMatchesTheModel) {
    const std::string skelPath = skeltest::dataPath("human.skel");
    const std::string posePath = skeltest::writeTmp("cli.pose", "4 30 0 0\n9 0 0 -60.5\n");
    const CliRun r = cli("dump " + skelPath + " --pose " + posePath);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);

    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeleton(skelPath.c_str()));
    ASSERT_TRUE(m.loadPose(posePath.c_str()));
    ASSERT_EQ(j["joints"].size(), 13u);
    ASSERT_EQ(j["bones"].size(), 12u);
    for (std::size_t i = 0; i < 13; ++i) {
        const auto& joint = j["joints"][i];
        EXPECT_EQ(joint["index"], i);
        EXPECT_EQ(joint["parent"], m.parent(static_cast<int>(i)));
        ASSERT_EQ(joint["world"].size(), 16u);
        for (int e = 0; e < 16; ++e) {
            // Column-major, and the text reads back to the very same float.
            EXPECT_EQ(joint["world"][e].get<float>(), m.jointMatList[i][e / 4][e % 4]);
        }
    }
    for (std::size_t k = 0; k < 12; ++k) {
        const auto& bone = j["bones"][k];
        EXPECT_EQ(bone["child"], m.boneChild(k));
        EXPECT_EQ(bone["parent"], m.parent(m.boneChild(k)));
        for (int e = 0; e < 16; ++e) {
            EXPECT_EQ(bone["world"][e].get<float>(), m.boneMatList[k][e / 4][e % 4]);
        }
    }
    // Numbers are short: 0.24 stays "0.24", not 0.23999999463558197.
    EXPECT_NE(r.out.find("0.24"), std::string::npos);
    EXPECT_EQ(r.out.find("0.2399999"), std::string::npos);
}

TEST(CliDump, BadPoseIsExitOneAndNoOutput) {
    const std::string posePath = skeltest::writeTmp("cli-bad.pose", "40 0 0 0\n");
    const CliRun r = cli("dump --pose " + posePath);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, posePath +
                         ":1: error: joint index 40 is out of range: the skeleton has 13 joints "
                         "(0..12)\n");
}

TEST(CliRender, WritesThePngOfTheGoldenView) {
    const std::string out = skeltest::tmpPath("human.png");
    const CliRun r = cli("render " + skeltest::dataPath("human.skel") + " -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, out + "\n");
    skel::Image actual, golden;
    skel::Diagnostic d;
    ASSERT_TRUE(skel::readPng(out, actual, d)) << d.str();
    ASSERT_TRUE(skel::readPng(std::string(SKELETON_GOLDEN_DIR) + "/human-rest.png", golden, d));
    EXPECT_TRUE(skeltest::compareImages(golden, actual).matches());
}

TEST(CliRender, SizeRotateZoomAndPose) {
    const std::string out = skeltest::tmpPath("small.png");
    const CliRun r = cli("render " + skeltest::dataPath("snake.skel") + " --pose " +
                         skeltest::dataPath("poses/snake-coil.pose") +
                         " --size 320x240 --rotate 10,20,30 --zoom 1.5 --pan 0.1,-0.1 -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    skel::Image image;
    skel::Diagnostic d;
    ASSERT_TRUE(skel::readPng(out, image, d)) << d.str();
    EXPECT_EQ(image.width, 320);
    EXPECT_EQ(image.height, 240);
}

TEST(CliRender, BadValuesAreExitOneWithAMessage) {
    const std::string out = skeltest::tmpPath("never.png");
    const std::pair<const char*, const char*> cases[] = {
        {"--size 0x600", "--size '0x600' is invalid"},
        {"--size -5x600", "is invalid"},
        {"--size 20000x10", "each 1..16384"},
        {"--size big", "expected WIDTHxHEIGHT"},
        {"--size 800x600x2", "is invalid"},
        {"--zoom 0", "--zoom must be from 0.02 to 50, as in the window"},
        {"--zoom -2", "--zoom must be from"},
        {"--zoom 0.019", "--zoom must be from"},
        {"--zoom 50.1", "--zoom must be from"},
        {"--zoom 1e30", "--zoom must be from"},
        {"--zoom nan", "--zoom must be from"},
        {"--rotate nan,0,0", "--rotate angles must be finite"},
    };
    for (const auto& [args, words] : cases) {
        const CliRun r = cli("render -o " + out + " " + args);
        EXPECT_EQ(r.status, 1) << args << ": " << r.err;
        EXPECT_NE(r.err.find(words), std::string::npos) << args << ": " << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliRender, UnwritableOutputNamesThePath) {
    const std::string out = skeltest::tmpPath("no/such/folder/out.png");
    const CliRun r = cli("render -o " + out);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, out + ": error: cannot write: No such file or directory\n");
    EXPECT_EQ(r.out, "");
}

TEST(CliRender, BadInputsFailBeforeAnyRendering) {
    const std::string bad = skeltest::writeTmp("bad.skel", "0 0 0 -1\n0 0 0 -1\n");
    const CliRun r = cli("render " + bad + " -o " + skeltest::tmpPath("x.png"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(bad + ":2: error: a second root"), std::string::npos) << r.err;
    const CliRun missing = cli("render " + skeltest::tmpPath("gone.skel") + " -o x.png");
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.err.find("gone.skel: error: cannot open file"), std::string::npos);
}

TEST(CliRender, NoGlContextIsExitOne) {
    // Mesa refuses a 3.3 core context when told it only has GL 2.1.
    const CliRun r = cli("render -o " + skeltest::tmpPath("x.png"), "MESA_GL_VERSION_OVERRIDE=2.1");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "skeleton-cli: error: cannot create an OpenGL 3.3 core context with OSMesa\n");
}

TEST(CliRender, MissingOutputIsUsage) {
    const CliRun r = cli("render");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--output is required"), std::string::npos) << r.err;
}
