#include "scene/environment_source.h"

#include "lighting/environment_image.h"
#include "lighting/studio_environment.h"

namespace glint {

Result<RadianceImage> readEnvironment(const std::string& sourceSpec) {
    if (sourceSpec.empty()) return Error{"empty environment source (use 'default' or an image path)"};
    // The studio is generated at the probes' resolution so that it is filtered exactly as a real probe is.
    if (sourceSpec == "default") return makeStudioEnvironment(1024, 512);
    return loadEnvironmentImage(sourceSpec);
}

}  // namespace glint
