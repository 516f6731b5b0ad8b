// skeleton-cli end to end: the real binary, its output, messages and exit codes.
#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "CliRun.h"
#include "ImageCompare.h"
#include "TestUtil.h"
#include "skeleton/model/SkeletalModel.h"

namespace {

bool isCharDevice(const std::string& path) {
    struct stat st;
    return ::lstat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

bool isPng(const std::string& bytes) {
    return bytes.rfind("\x89PNG\r\n", 0) == 0;
}

}  // namespace

TEST(CliCheck, PrintsASummaryLine) {
    const std::string path = skeltest::dataPath("human.skel");
    const CliRun r = cli("check " + path);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out,
              path + ": 13 joints, 12 bones, depth 5, root joint 0\n" + path +
                  ": plane x = 0 through the root (normal 1 0 0): 5 pairs, 3 on the plane\n");
}

TEST(CliCheck, DefaultsToTheBuiltInFigure) {
    const CliRun r = cli("check");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out,
              "<built-in human.skel>: 13 joints, 12 bones, depth 5, root joint 0\n"
              "<built-in human.skel>: plane x = 0 through the root (normal 1 0 0): 5 pairs, 3 on "
              "the plane\n");
}

TEST(CliCheck, CountsInTheSingular) {
    const std::string one = skeltest::writeTmp("one.skel", "0 0 0 -1\n");
    const std::string two = skeltest::writeTmp("two.skel", "0 0 0 -1\n0 1 0 0\n");
    const CliRun r1 = cli("check " + one);
    const CliRun r2 = cli("check " + two);
    EXPECT_EQ(r1.status, 0) << r1.err;
    EXPECT_EQ(r2.status, 0) << r2.err;
    EXPECT_EQ(r1.out, one + ": 1 joint, 0 bones, depth 0, root joint 0\n" + one +
                          ": no mirror symmetry found\n");
    EXPECT_EQ(r2.out, two + ": 2 joints, 1 bone, depth 1, root joint 0\n" + two +
                          ": no mirror symmetry found\n");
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
    for (const char* args :
         {"--help", "check --help", "dump --help", "render --help", "mirror --help"}) {
        const CliRun r = cli(args);
        EXPECT_EQ(r.status, 0) << args;
        EXPECT_NE(r.out.find("Usage"), std::string::npos) << args << ": " << r.out;
    }
    const std::pair<const char*, const char*> cases[] = {
        {"",
         "skeleton-cli: error: a command is required: check, dump, render, convert, mirror, "
         "stats or compare (see 'skeleton-cli --help')\n"},
        {"frobnicate",
         "skeleton-cli: error: unknown command 'frobnicate': expected check, dump, "
         "render, convert, mirror, stats or compare (see 'skeleton-cli --help')\n"},
        {"check --bogus",
         "skeleton-cli: error: unexpected argument '--bogus' (see 'skeleton-cli "
         "check --help')\n"},
        {"dump --pose",
         "skeleton-cli: error: --pose needs a value (see 'skeleton-cli dump "
         "--help')\n"},
        // check and render take several files; dump one.
        {"dump a b",
         "skeleton-cli: error: unexpected argument 'b' (see 'skeleton-cli dump "
         "--help')\n"},
        {"dump - --pose -",
         "skeleton-cli: error: FILE and --pose cannot both be '-': standard "
         "input can be read once (see 'skeleton-cli dump --help')\n"},
    };
    for (const auto& [args, message] : cases) {
        const CliRun r = cli(args);
        EXPECT_TRUE(isUsageError(r)) << "'" << args << "'";
        EXPECT_EQ(r.err, message) << "'" << args << "'";
    }
}

// CLI11's parse errors in the program's words, one line each, exit 2: the
// option at fault, and the words left over in the order they were given.
TEST(CliUsage, ParseErrorsNameTheOptionAndKeepTheWordsInOrder) {
    const std::string skel = skeltest::dataPath("human.skel");
    const std::string out = skeltest::tmpPath("never.bvh");
    const std::pair<std::string, std::string> cases[] = {
        {"dump a b c", "unexpected arguments 'b c' (see 'skeleton-cli dump --help')"},
        {"dump -- a b", "unexpected argument 'b' (see 'skeleton-cli dump --help')"},
        {"stats " + skel + " --frame 1",
         "unexpected arguments '--frame 1' (see 'skeleton-cli stats --help')"},
        {"-x check", "unexpected argument '-x' (see 'skeleton-cli check --help')"},
        {"convert " + skel + " -o " + out + " --frames 1:2",
         "unexpected arguments '--frames 1:2' (see 'skeleton-cli convert --help')"},
        {"mirror " + skel + " -o - --frames 1:2",
         "unexpected arguments '--frames 1:2' (see 'skeleton-cli mirror --help')"},
        {"dump --pose a --pose b",
         "--pose is given 2 times: give it once (see 'skeleton-cli dump --help')"},
        {"dump --frame 1 --frame 2 --frame 3",
         "--frame is given 3 times: give it once (see 'skeleton-cli dump --help')"},
        {"render -o a.png -o b.png",
         "--output is given 2 times: give it once (see 'skeleton-cli render --help')"},
        {"dump --pose=", "--pose needs a value (see 'skeleton-cli dump --help')"},
        {"dump --pose a --pose b --time", "--time needs a value (see 'skeleton-cli dump --help')"},
        {"convert " + skel + " --time", "--time needs a value (see 'skeleton-cli convert --help')"},
        {"convert", "FILE is required (see 'skeleton-cli convert --help')"},
        {"mirror -o -", "FILE is required (see 'skeleton-cli mirror --help')"},
        {"convert " + skel, "--output is required (see 'skeleton-cli convert --help')"},
        // The README lists convert's --time, refused with its reason.
        {"convert " + skel + " -o " + out + " --time 1",
         "--time picks a moment between frames, which a BVH frame cannot hold: give --frame "
         "(see 'skeleton-cli convert --help')"},
        {"convert " + skel + " --time abc -o " + out,
         "--time picks a moment between frames, which a BVH frame cannot hold: give --frame "
         "(see 'skeleton-cli convert --help')"},
    };
    for (const auto& [args, message] : cases) {
        const CliRun r = cli(args);
        EXPECT_TRUE(isUsageError(r)) << args;
        EXPECT_EQ(r.err, "skeleton-cli: error: " + message + "\n") << args;
    }
    EXPECT_FALSE(std::filesystem::exists(out));
}

// A FILE that must be given does not claim a default; one that may be left
// out names the built-in figure.
TEST(CliUsage, HelpSaysWhichFileIsRequired) {
    for (const char* command : {"check", "dump", "render", "convert", "mirror"}) {
        const CliRun r = cli(std::string(command) + " --help");
        ASSERT_EQ(r.status, 0) << command;
        const auto begin = r.out.find("  FILE ");
        ASSERT_NE(begin, std::string::npos) << r.out;
        const std::string line = r.out.substr(begin, r.out.find('\n', begin) - begin);
        const bool required = line.find("REQUIRED") != std::string::npos;
        EXPECT_EQ(required, command == std::string("convert") || command == std::string("mirror"))
            << line;
        EXPECT_NE(line.find("(default: the built-in 13-joint human figure)") == std::string::npos,
                  !required)
            << line;
    }
    EXPECT_NE(cli("convert --help").out.find("--time TEXT                 Refused"),
              std::string::npos);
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

TEST(CliDump, APoseSavedForAnotherSkeletonWarnsOrSaysWhich) {
    struct Case {
        const char* name;
        const char* text;
        int status;
        const char* err;  // after the pose's path; "" for nothing at all
    };
    const Case cases[] = {
        {"cli-other.pose", "# pose for robot.skel (13 joints)\n4 30 0 0\n", 0,
         ":1: warning: the pose was saved for robot.skel (13 joints), not for this skeleton, "
         "human.skel (13 joints)\n"},
        {"cli-snake.pose", "# pose for snake.skel (40 joints)\n39 0 0 5\n", 1,
         ":2: error: joint index 39 is out of range: the skeleton has 13 joints (0..12); the pose "
         "was saved for snake.skel (40 joints)\n"},
        {"cli-own.pose", "# pose for human.skel (13 joints)\n4 30 0 0\n", 0, ""},
    };
    for (const Case& c : cases) {
        const std::string pose = skeltest::writeTmp(c.name, c.text);
        const CliRun r = cli("dump " + skeltest::dataPath("human.skel") + " --pose " + pose);
        EXPECT_EQ(r.status, c.status) << c.name << ": " << r.err;
        EXPECT_EQ(r.err, *c.err ? pose + c.err : "") << c.name;
    }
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

// Every option's bad values: a usage error naming the option, the value and
// its range, before any file is read or written.
TEST(CliRender, BadValuesAreUsageErrorsNamingTheRange) {
    const std::string out = skeltest::tmpPath("never.png");
    const std::string size = "expected WIDTHxHEIGHT, each side 1 to 16384 pixels (e.g. 800x600)";
    const std::string zoom = "expected a scale from 0.02 to 50, as in the window";
    const std::string rotate = "expected X,Y,Z in degrees, each from -360 to 360";
    const std::string pan = "expected X,Y in view units, each from -20 to 20";
    const std::pair<const char*, std::string> cases[] = {
        {"--size abc", "--size 'abc' is invalid: " + size},
        {"--size big", "--size 'big' is invalid: " + size},
        {"--size 800x600x2", "--size '800x600x2' is invalid: " + size},
        {"--size 800x", "--size '800x' is invalid: " + size},
        {"--size x600", "--size 'x600' is invalid: " + size},
        {"--size 0x5", "--size '0x5' is out of range: " + size},
        {"--size 0x600", "--size '0x600' is out of range: " + size},
        {"--size -5x600", "--size '-5x600' is out of range: " + size},
        {"--size 20000x10", "--size '20000x10' is out of range: " + size},
        {"--size 16385x16384", "--size '16385x16384' is out of range: " + size},
        {"--size 99999999999x1", "--size '99999999999x1' is out of range: " + size},
        {"--zoom abc", "--zoom 'abc' is invalid: " + zoom},
        {"--zoom 1,2", "--zoom '1,2' is invalid: " + zoom},
        {"--zoom 0", "--zoom '0' is out of range: " + zoom},
        {"--zoom -2", "--zoom '-2' is out of range: " + zoom},
        {"--zoom 0.019", "--zoom '0.019' is out of range: " + zoom},
        {"--zoom 50.1", "--zoom '50.1' is out of range: " + zoom},
        {"--zoom 100", "--zoom '100' is out of range: " + zoom},
        {"--zoom 1e30", "--zoom '1e30' is out of range: " + zoom},
        {"--zoom 1e999", "--zoom '1e999' is out of range: " + zoom},
        {"--zoom nan", "--zoom 'nan' is out of range: " + zoom},
        {"--zoom inf", "--zoom 'inf' is out of range: " + zoom},
        {"--rotate 1,2", "--rotate '1,2' is invalid: " + rotate},
        {"--rotate 1,2,3,4", "--rotate '1,2,3,4' is invalid: " + rotate},
        {"--rotate 1,,3", "--rotate '1,,3' is invalid: " + rotate},
        {"--rotate a,b,c", "--rotate 'a,b,c' is invalid: " + rotate},
        {"--rotate nan,0,0", "--rotate 'nan,0,0' is out of range: " + rotate},
        {"--rotate 0,inf,0", "--rotate '0,inf,0' is out of range: " + rotate},
        {"--rotate 0,0,361", "--rotate '0,0,361' is out of range: " + rotate},
        {"--pan 1", "--pan '1' is invalid: " + pan},
        {"--pan 1,2,3", "--pan '1,2,3' is invalid: " + pan},
        {"--pan 1e30,0", "--pan '1e30,0' is out of range: " + pan},
        {"--pan 0,-20.5", "--pan '0,-20.5' is out of range: " + pan},
        {"--pan nan,0", "--pan 'nan,0' is out of range: " + pan},
    };
    for (const auto& [args, words] : cases) {
        const CliRun r = cli("render -o " + out + " " + args);
        EXPECT_TRUE(isUsageError(r)) << args;
        EXPECT_EQ(r.err, "skeleton-cli: error: " + words + " (see 'skeleton-cli render --help')\n")
            << args;
    }
    // CLI11's own checks come out the same way.
    for (const char* args : {"--zoom", "--size", "--rotate", "--pan", "--pose", "-o"}) {
        const CliRun r = cli(std::string("render -o ") + out + " " + args);
        EXPECT_TRUE(isUsageError(r)) << args;
    }
    const CliRun empty = cli("render -o ''");
    EXPECT_TRUE(isUsageError(empty));
    EXPECT_NE(empty.err.find("--output is empty"), std::string::npos) << empty.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliRender, ValuesAtTheEndsOfEachRangeAreAccepted) {
    const std::string out = skeltest::tmpPath("edges.png");
    for (const char* args : {"--size 1x1 --zoom 0.02 --rotate -360,360,0 --pan -20,20",
                             "--size 16384x1 --zoom 50", "--size 1x16384 --rotate=-10,0,0"}) {
        const CliRun r = cli("render -o " + out + " " + args);
        EXPECT_EQ(r.status, 0) << args << ": " << r.err;
        EXPECT_EQ(r.err, "") << args;
    }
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

// ---- Inputs: standard input, pipes, and what is refused.

TEST(CliInput, DashPipesAndDevStdinAreRead) {
    const std::string path = skeltest::dataPath("human.skel");
    const std::string summary = ": 13 joints, 12 bones, depth 5, root joint 0\n";
    const std::string symmetry =
        ": plane x = 0 through the root (normal 1 0 0): 5 pairs, 3 on the plane\n";
    const CliRun dash = piped("cat " + path + " |", "check -");
    EXPECT_EQ(dash.status, 0) << dash.err;
    EXPECT_EQ(dash.out, "<stdin>" + summary + "<stdin>" + symmetry);
    const CliRun redirected = cli("check - < " + path);
    EXPECT_EQ(redirected.out, "<stdin>" + summary + "<stdin>" + symmetry) << redirected.err;
    const CliRun devStdin = piped("cat " + path + " |", "check /dev/stdin");
    EXPECT_EQ(devStdin.status, 0) << devStdin.err;
    EXPECT_EQ(devStdin.out, "/dev/stdin" + summary + "/dev/stdin" + symmetry);
    const CliRun devStdinFile = cli("check /dev/stdin < " + path);
    EXPECT_EQ(devStdinFile.out, "/dev/stdin" + summary + "/dev/stdin" + symmetry)
        << devStdinFile.err;
    // Process substitution: a pipe named /dev/fd/N.
    const CliRun substituted = piped("bash -c '", std::string("check <(cat ") + path + ")'");
    EXPECT_EQ(substituted.status, 0) << substituted.err;
    EXPECT_NE(substituted.out.find("/dev/fd/"), std::string::npos) << substituted.out;
    EXPECT_NE(substituted.out.find(summary), std::string::npos) << substituted.out;
}

TEST(CliInput, APoseFromStandardInput) {
    const std::string skel = skeltest::dataPath("human.skel");
    const CliRun fromFile =
        cli("dump " + skel + " --pose " + skeltest::dataPath("poses/human-wave.pose"));
    const CliRun fromPipe = piped("cat " + skeltest::dataPath("poses/human-wave.pose") + " |",
                                  "dump " + skel + " --pose -");
    ASSERT_EQ(fromPipe.status, 0) << fromPipe.err;
    EXPECT_EQ(fromPipe.out, fromFile.out);
    const CliRun bad = piped("printf '40 0 0 0\\n' |", "dump --pose -");
    EXPECT_EQ(bad.status, 1);
    EXPECT_EQ(bad.err,
              "<stdin>:1: error: joint index 40 is out of range: the skeleton has 13 "
              "joints (0..12)\n");
}

TEST(CliInput, BadStreamsNameTheirLine) {
    EXPECT_TRUE(isInputError(piped("printf '0 0 0 -1\\n0 0 x 0\\n' |", "check -"),
                             "<stdin>:2: error: field 3 (tz) 'x' is not a number\n"));
    EXPECT_TRUE(isInputError(piped("printf '0 0 0 -1\\n\\n0 1\\0 0 0\\n' |", "check -"),
                             "<stdin>:3: error: NUL byte in line: this is not a text file\n"));
}

TEST(CliInput, ABadLineStopsAnEndlessStreamThere) {
    // `yes` writes for ever: reading to the end would mean reading to the
    // 512 MiB limit, and that error instead of the line's.
    EXPECT_TRUE(isInputError(piped("{ printf '0 0 garbage -1\\n'; yes '0 0 0 0'; } |", "check -"),
                             "<stdin>:1: error: field 3 (tz) 'garbage' is not a number\n"));
    EXPECT_TRUE(isInputError(piped("yes 1 | tr -d '\\n' |", "check -"),
                             "<stdin>:1: error: line is longer than the limit of 4096 bytes\n"));
}

TEST(CliInput, DevicesAndDirectoriesAreRefusedAtOnce) {
    EXPECT_TRUE(isInputError(cli("check /dev/zero"),
                             "/dev/zero: error: cannot read: it is a character device, not a "
                             "regular file\n"));
    // Standard input that never ends: stopped at its first chunk.
    EXPECT_TRUE(isInputError(cli("check - < /dev/zero"),
                             "<stdin>:1: error: NUL byte in line: this is not a text file\n"));
    EXPECT_TRUE(isInputError(
        cli("check " + skeltest::tmpDir()),
        skeltest::tmpDir() + ": error: cannot read: it is a directory, not a regular file\n"));
    const CliRun pose = cli("dump --pose /dev/zero");
    EXPECT_EQ(pose.status, 1);
    EXPECT_NE(pose.err.find("/dev/zero: error: cannot read: it is a character device"),
              std::string::npos)
        << pose.err;
}

TEST(CliInput, AFileOfZerosIsRejectedAtLineOne) {
    // 300 MB, sparse: rejected at its first chunk, not read whole.
    const std::string path = skeltest::tmpPath("zeros.skel");
    std::filesystem::remove(path);
    { std::ofstream(path, std::ios::binary); }
    std::filesystem::resize_file(path, std::uintmax_t{300} << 20);
    const CliRun r = cli("check " + path);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, path + ":1: error: NUL byte in line: this is not a text file\n");
    std::filesystem::remove(path);
}

// ---- Outputs: by kind of path.

TEST(CliOutput, ASymlinkIsWrittenThroughAndKept) {
    const std::string real = skeltest::writeTmp("real.png", "old");
    const std::string link = skeltest::tmpPath("link.png");
    std::filesystem::remove(link);
    std::filesystem::create_symlink("real.png", link);
    const CliRun r = cli("render --size 64x48 -o " + link);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, link + "\n");
    EXPECT_TRUE(std::filesystem::is_symlink(link));
    EXPECT_EQ(std::filesystem::read_symlink(link), "real.png");
    EXPECT_TRUE(isPng(skeltest::readAll(real)));
}

TEST(CliOutput, DevNullIsWrittenIntoAndStaysADevice) {
    const CliRun r = cli("render --size 64x48 -o /dev/null");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "/dev/null\n");
    EXPECT_TRUE(isCharDevice("/dev/null"));
    const CliRun full = cli("render --size 64x48 -o /dev/full");
    EXPECT_EQ(full.status, 1);
    EXPECT_EQ(full.err, "/dev/full: error: is a character device, not a file\n");
    EXPECT_TRUE(isCharDevice("/dev/full"));
}

TEST(CliOutput, DashAndDevStdoutWriteThePngToStandardOutput) {
    for (const char* path : {"-", "/dev/stdout"}) {
        const CliRun r = cli(std::string("render --size 64x48 -o ") + path);
        ASSERT_EQ(r.status, 0) << path << ": " << r.err;
        EXPECT_TRUE(isPng(r.out)) << path;  // The PNG alone: no path after it.
        const std::string file = skeltest::writeTmp("from-stdout.png", r.out);
        skel::Image image;
        skel::Diagnostic d;
        ASSERT_TRUE(skel::readPng(file, image, d)) << d.str();
        EXPECT_EQ(image.width, 64);
        EXPECT_EQ(image.height, 48);
    }
    EXPECT_FALSE(std::filesystem::exists("-"));
    // Standard output sent to /dev/null: written into, still the device.
    const CliRun toNull = cli("render --size 64x48 -o /dev/stdout > /dev/null");
    EXPECT_EQ(toNull.status, 0) << toNull.err;
    EXPECT_TRUE(isCharDevice("/dev/null"));
    EXPECT_TRUE(std::filesystem::is_symlink("/dev/stdout"));
    // Standard output sent to a file: the file is the PNG.
    const std::string file = skeltest::tmpPath("redirected.png");
    const CliRun toFile = cli("render --size 64x48 -o /dev/stdout > " + file);
    EXPECT_EQ(toFile.status, 0) << toFile.err;
    EXPECT_TRUE(isPng(skeltest::readAll(file)));
}

TEST(CliOutput, ADirectoryOrAFifoIsRefusedByKind) {
    const std::string dir = skeltest::tmpPath("out.png");
    std::filesystem::create_directories(dir);
    const CliRun r = cli("render --size 64x48 -o " + dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, dir + ": error: is a directory, not a file\n");
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(std::filesystem::is_directory(dir));

    const std::string fifo = skeltest::tmpPath("fifo.png");
    std::filesystem::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    const CliRun f = cli("render --size 64x48 -o " + fifo);  // No reader: must not block.
    EXPECT_EQ(f.status, 1);
    EXPECT_EQ(f.err, fifo + ": error: is a FIFO (named pipe), not a file\n");
    EXPECT_TRUE(std::filesystem::is_fifo(fifo));
}

// ---- dump's bytes, and the largest size.

// The numbers of a JSON text, in order, and the text with each number
// replaced by N (JSON numbers: -?digits[.digits][e[+-]digits]). By hand, not
// std::regex, whose GCC 12 headers warn (maybe-uninitialized) under ASan.
std::pair<std::string, std::vector<std::string>> splitNumbers(const std::string& text) {
    std::pair<std::string, std::vector<std::string>> out;
    const auto digit = [&](std::size_t i) {
        return i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]));
    };
    const auto digits = [&](std::size_t i) {
        while (digit(i)) {
            ++i;
        }
        return i;
    };
    for (std::size_t i = 0; i < text.size();) {
        if (!digit(i) && !(text[i] == '-' && digit(i + 1))) {
            out.first += text[i++];
            continue;
        }
        std::size_t end = digits(text[i] == '-' ? i + 1 : i);
        if (end < text.size() && text[end] == '.' && digit(end + 1)) {
            end = digits(end + 1);
        }
        if (end + 1 < text.size() && text[end] == 'e' &&
            (text[end + 1] == '-' || text[end + 1] == '+') && digit(end + 2)) {
            end = digits(end + 2);
        }
        out.second.push_back(text.substr(i, end - i));
        out.first += 'N';
        i = end;
    }
    return out;
}

// nlohmann::json's dump() of the document dump writes gives back the same
// bytes, but for the numbers whose shortest text nlohmann's Grisu2 misses
// (it writes -0.15999998000000001 for -0.15999998): those read back the same
// and are shorter in ours.
TEST(CliDump, OutputIsNlohmannsDumpWithTheShortestNumbers) {
    for (const std::string& args :
         {std::string(""), skeltest::dataPath("snake.skel") + " --pose " +
                               skeltest::dataPath("poses/snake-coil.pose")}) {
        const CliRun r = cli("dump " + args);
        ASSERT_EQ(r.status, 0) << r.err;
        const std::string theirs = nlohmann::ordered_json::parse(r.out).dump() + "\n";
        const auto ours = splitNumbers(r.out);
        const auto nlohmanns = splitNumbers(theirs);
        EXPECT_EQ(ours.first, nlohmanns.first);
        ASSERT_EQ(ours.second.size(), nlohmanns.second.size());
        ASSERT_GT(ours.second.size(), 100u);
        for (std::size_t k = 0; k < ours.second.size(); ++k) {
            const std::string& a = ours.second[k];
            const std::string& b = nlohmanns.second[k];
            EXPECT_EQ(std::stod(a), std::stod(b)) << a << " " << b;
            EXPECT_TRUE(a == b || a.size() < b.size()) << a << " " << b;
        }
    }
    EXPECT_NE(cli("dump").out.find(",-0.15999998,"), std::string::npos);
    const CliRun one = cli("dump " + skeltest::writeTmp("one.skel", "0 0 0 -1\n"));
    EXPECT_EQ(one.out,
              "{\"joints\":[{\"index\":0,\"name\":\"joint0\",\"parent\":-1,\"end_site\":false,"
              "\"world\":[1.0,0.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,1.0]}],"
              "\"bones\":[]}\n");
}

// The largest side the renderer takes, in width and in height (drawn in
// 4096-pixel tiles): the whole of each image is drawn, seams included. Two
// strips check each side's limit and each direction's tile seams at a
// sixty-fourth of a 16384-square's pixels (that square took minutes under
// ASan in CI, for the same code).
TEST(CliRender, TheLargestSizeRenders) {
    for (const auto& [width, height] : {std::pair{16384, 256}, {256, 16384}}) {
        const std::string size = std::to_string(width) + "x" + std::to_string(height);
        const std::string out = skeltest::tmpPath("largest.png");
        const CliRun r = cli("render --size " + size + " -o " + out);
        ASSERT_EQ(r.status, 0) << size << ": " << r.err;
        skel::Image image;
        skel::Diagnostic d;
        ASSERT_TRUE(skel::readPng(out, image, d)) << d.str();
        std::filesystem::remove(out);
        ASSERT_EQ(image.width, width);
        ASSERT_EQ(image.height, height);
        // Background (0.95 grey) at the corners and either side of a tile's
        // edge along the long side, and the green skeleton drawn.
        const bool wide = width > height;
        const int w = width - 1, h = height - 1;
        for (const auto& [x, y] : {std::pair{0, 0},
                                   {w, 0},
                                   {0, h},
                                   {w, h},
                                   wide ? std::pair{4095, 10} : std::pair{10, 4095},
                                   wide ? std::pair{4096, 10} : std::pair{10, 4096}}) {
            EXPECT_EQ(image.pixel(x, y)[0], 242) << size << " at " << x << "," << y;
        }
        std::size_t skeletonPixels = 0;
        for (int y = 0; y < image.height; ++y) {
            for (int x = 0; x < image.width; ++x) {
                const std::uint8_t* p = image.pixel(x, y);
                skeletonPixels += p[1] > p[0] + 40;
            }
        }
        EXPECT_GT(skeletonPixels, 1000u) << size;
    }
}

// --view's presets are the rotations the docs give them, --ortho is a
// different picture of the same framing, and a bad or doubled view is a
// usage error that writes nothing.
TEST(CliRender, ViewPresetsAreTheirRotationsAndOrthoDiffers) {
    const std::string skel = skeltest::dataPath("human.skel") + " --pose " +
                             skeltest::dataPath("poses/human-kick.pose") + " --size 200x150";
    const auto render = [&](const std::string& name, const std::string& options) {
        const std::string out = skeltest::tmpPath(name);
        const CliRun r = cli("render " + skel + " " + options + " -o " + out);
        EXPECT_EQ(r.status, 0) << options << ": " << r.err;
        skel::Image image;
        skel::Diagnostic d;
        EXPECT_TRUE(skel::readPng(out, image, d)) << d.str();
        return image;
    };
    const skel::Image front = render("front.png", "--view front");
    EXPECT_TRUE(skeltest::compareImages(render("default.png", ""), front).matches());
    EXPECT_TRUE(skeltest::compareImages(render("rot-side.png", "--rotate 0,-90,0"),
                                        render("side.png", "--view side"))
                    .matches());
    EXPECT_TRUE(skeltest::compareImages(render("rot-top.png", "--rotate 90,0,0"),
                                        render("top.png", "--view top"))
                    .matches());
    EXPECT_FALSE(skeltest::compareImages(front, render("side2.png", "--view side")).matches());
    EXPECT_FALSE(
        skeltest::compareImages(front, render("ortho.png", "--view front --ortho")).matches());
    const std::string never = skeltest::tmpPath("never-view.png");
    const std::pair<const char*, const char*> bad[] = {
        {"--view back", "--view 'back' is invalid: expected front, side or top"},
        {"--view side --rotate 0,10,0", "--view side and --rotate 0,10,0 both turn the view"},
    };
    for (const auto& [options, words] : bad) {
        const CliRun r = cli("render " + skel + " " + options + " -o " + never);
        EXPECT_EQ(r.status, 2) << options;
        EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(never)) << options;
    }
}
