#pragma once
// glint record and glint calibrate: the camera-capture subcommands (docs/capture.md).
#include <string>
#include <vector>

namespace glint::cli {

int recordCommand(const std::vector<std::string>& arguments);
int calibrateCommand(const std::vector<std::string>& arguments);

}  // namespace glint::cli
