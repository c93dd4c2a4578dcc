#pragma once
// The rig's cameras: facing, pinhole intrinsics and the fixed axes of CONVENTIONS.md.
// Camera frame: x along image-right, y along image-down, z along the optical axis.
// Front camera (looks along +z, faces the user): image-right is world -x, image-down is -y.
// Back camera (looks along -z): image-right is world +x, image-down is -y.
#include <glint/Result.h>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <string_view>

namespace glint::camera {

enum class CameraFacing { Front, Back };
std::string_view facingName(CameraFacing facing);

// Device-frame direction -> the facing's camera frame and back (both are rotations by 180 degrees).
glm::vec3 deviceToFacing(CameraFacing facing, glm::vec3 device);
glm::vec3 facingToDevice(CameraFacing facing, glm::vec3 camera);

// Pixel coordinates are continuous, pixel (i, j) covering [i, i + 1) x [j, j + 1), centre (i + 0.5, j + 0.5).
struct Intrinsics {
    double fx = 0.0, fy = 0.0;  // focal lengths in pixels
    double cx = 0.0, cy = 0.0;  // principal point in pixels
    bool operator==(const Intrinsics&) const = default;
};

inline constexpr double kDefaultFrontFovDegrees = 56.0;  // PlayStation Eye pair of the seed (section 4.1)
inline constexpr double kDefaultBackFovDegrees = 75.0;

class CameraModel {
public:
    CameraModel() = default;
    // Square pixels, principal point at the image centre; the horizontal field of view spans the full width.
    static Result<CameraModel> fromHorizontalFov(CameraFacing facing, int width, int height, double horizontalFovDegrees);
    static Result<CameraModel> fromIntrinsics(CameraFacing facing, int width, int height, Intrinsics intrinsics);

    CameraFacing facing() const { return facing_; }
    int width() const { return width_; }
    int height() const { return height_; }
    const Intrinsics& intrinsics() const { return intrinsics_; }
    double horizontalFovDegrees() const;
    double verticalFovDegrees() const;

    // Pinhole: false for a direction at or behind the camera's plane; `pixel` may lie outside the image.
    bool project(glm::vec3 deviceDirection, glm::vec2& pixel) const;
    // The unit device-frame direction seen through a pixel position.
    glm::vec3 ray(glm::vec2 pixel) const;
    bool contains(glm::vec2 pixel) const {
        return pixel.x >= 0.0f && pixel.y >= 0.0f && pixel.x <= static_cast<float>(width_) && pixel.y <= static_cast<float>(height_);
    }

    // Angles (radians) from the optical axis to the image's left, right, top and bottom edges.
    double leftAngle() const;
    double rightAngle() const;
    double topAngle() const;
    double bottomAngle() const;

private:
    CameraFacing facing_ = CameraFacing::Front;
    int width_ = 0;
    int height_ = 0;
    Intrinsics intrinsics_;
};

}  // namespace glint::camera
