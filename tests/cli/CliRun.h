// Running the real skeleton-cli from a test: its exit status, stdout and
// stderr (SKELETON_CLI is the binary's path).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>

#include "TestUtil.h"

// Where a run's stderr goes: one file a test process, as ctest runs tests in
// parallel.
inline std::string cliStderrPath() {
    return skeltest::tmpPath("cli-stderr-" + std::to_string(::getpid()) + ".txt");
}

struct CliRun {
    int status = -1;
    std::string out;  // stdout
    std::string err;  // stderr
};

// Runs `command` in the shell, with stdout and stderr captured.
inline CliRun shell(const std::string& command) {
    const std::string errPath = cliStderrPath();
    const std::string cmd = command + " 2>" + errPath;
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

// Runs `before` SKELETON_CLI `args` in the shell ("cat f |" pipes into it,
// "env A=1" sets a variable).
inline CliRun piped(const std::string& before, const std::string& args) {
    return shell(before + " " + SKELETON_CLI + " " + args);
}

// Runs skeleton-cli with `args` (already shell-quoted where needed), with
// `env` (NAME=value ...) set for it.
inline CliRun cli(const std::string& args, const std::string& env = "") {
    return piped(env.empty() ? "" : "env " + env, args);
}

// A usage error: exit 2, nothing on stdout, one line on stderr in the
// program's style pointing to --help.
inline ::testing::AssertionResult isUsageError(const CliRun& r) {
    const bool oneLine = !r.err.empty() && r.err.find('\n') == r.err.size() - 1;
    if (r.status == 2 && r.out.empty() && oneLine && r.err.rfind("skeleton-cli: error: ", 0) == 0 &&
        r.err.find("--help") != std::string::npos) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "exit " << r.status << ", stdout '" << r.out << "', stderr '" << r.err << "'";
}

// Bad input: exit 1, nothing on stdout, and exactly `err` on stderr.
inline ::testing::AssertionResult isInputError(const CliRun& r, const std::string& err) {
    if (r.status == 1 && r.out.empty() && r.err == err) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "exit " << r.status << ", stdout '" << r.out << "', stderr '" << r.err << "'";
}
