#pragma once
// The subcommands of the glint program. Each returns the process exit code.
#include <string>
#include <vector>

namespace glint::cli {

int snapCommand(const std::vector<std::string>& arguments);
int lintCommand(const std::vector<std::string>& arguments);
int fmtCommand(const std::vector<std::string>& arguments);
int schemaCommand(const std::vector<std::string>& arguments);
int viewCommand(const std::vector<std::string>& arguments);
int bakeCommand(const std::vector<std::string>& arguments);
int benchCommand(const std::vector<std::string>& arguments);
int testCommand(const std::vector<std::string>& arguments);

}  // namespace glint::cli
