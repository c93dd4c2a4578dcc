#pragma once
// A scripted orientation: a text file of keys, one per line, `TIME_SECONDS YAW PITCH ROLL` (degrees,
// R = Ry(yaw) Rx(pitch) Rz(roll)); `#` starts a comment, blank lines are skipped, times strictly increase.
// Between two keys the orientation is the quaternion slerp of theirs (shortest arc); before the first key and after
// the last it stays at that key.
#include "scene/orientation_source.h"

#include <glm/gtc/quaternion.hpp>

#include <string>
#include <vector>

namespace glint {

struct OrientationKey {
    double timeSeconds = 0.0;
    glm::quat deviceToWorld{1.0f, 0.0f, 0.0f, 0.0f};
};

class OrientationScript final : public OrientationSource {
public:
    // Errors read "FILE:LINE: message".
    static Result<OrientationScript> load(const std::string& path);
    // `name` is what errors call the text (a file name); for tests and embedded scripts.
    static Result<OrientationScript> parse(const std::string& text, const std::string& name);

    Result<Orientation> sample(double seconds) override;
    std::string describe() const override;

    const std::vector<OrientationKey>& keys() const { return keys_; }

private:
    std::string name_;
    std::vector<OrientationKey> keys_;
};

}  // namespace glint
