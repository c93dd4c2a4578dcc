#pragma once
// Opens the environment a source string names (source/source_spec.h lists the forms; <lighting source="..."> and
// --env share them): the built-ins and image files as still sources, captured once; camera sources through
// capture/camera_environment.h.
#include "source/environment_source.h"

#include <memory>
#include <string>

namespace glint {

Result<std::unique_ptr<EnvironmentSource>> openEnvironmentSource(const std::string& sourceSpec);

// Opens the source and captures once: the environment a source string names right now.
Result<RadianceImage> readEnvironment(const std::string& sourceSpec);

}  // namespace glint
