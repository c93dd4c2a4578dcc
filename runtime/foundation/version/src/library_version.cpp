#include <glint/Version.h>

namespace glint {

const char* libraryVersion() { return GLINT_VERSION_STRING; }

}  // namespace glint
