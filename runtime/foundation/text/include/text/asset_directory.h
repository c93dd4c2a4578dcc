#pragma once
// Where this copy of Glint finds its assets (fonts/, probes/, models/, textures/): $GLINT_ASSET_DIR when it holds
// them, else the share/glint installed beside the library or program that carries this code, else the configured
// install prefix's (an installed copy) or the source tree's assets/ (a copy in the build tree, never an installed
// one). Looked up once per process; a GLINT_ASSET_DIR that lacks the assets is reported once on stderr.
#include <string>
#include <vector>

namespace glint {

// The file an asset folder must hold to be taken, relative to it.
inline constexpr const char* kDefaultFontFile = "fonts/DejaVuSans-Bold.ttf";

struct AssetDirectory {
    std::string path;                   // empty when no candidate holds the assets
    std::vector<std::string> searched;  // every folder looked in, in order
};

const AssetDirectory& assetDirectory();

}  // namespace glint
