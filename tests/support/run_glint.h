#pragma once
// Runs the glint program as a user would, for the CLI tests: its exit code and everything it printed.
#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace glint::test {

struct ProgramRun {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

// `arguments` is passed to the shell after the program's path (GLINT_CLI_PATH).
inline ProgramRun runGlint(const std::string& arguments) {
    ProgramRun run;
    const std::string command = std::string(GLINT_CLI_PATH) + " " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return run;
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
    const int status = pclose(pipe);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

}  // namespace glint::test
