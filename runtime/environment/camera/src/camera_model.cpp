#include "camera/camera_model.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>
#include <string>

namespace glint::camera {

std::string_view facingName(CameraFacing facing) { return facing == CameraFacing::Front ? "front" : "back"; }

glm::vec3 deviceToFacing(CameraFacing facing, glm::vec3 d) {
    return facing == CameraFacing::Front ? glm::vec3(-d.x, -d.y, d.z) : glm::vec3(d.x, -d.y, -d.z);
}

glm::vec3 facingToDevice(CameraFacing facing, glm::vec3 c) {
    return facing == CameraFacing::Front ? glm::vec3(-c.x, -c.y, c.z) : glm::vec3(c.x, -c.y, -c.z);
}

Result<CameraModel> CameraModel::fromHorizontalFov(CameraFacing facing, int width, int height, double horizontalFovDegrees) {
    if (!(horizontalFovDegrees > 1.0 && horizontalFovDegrees < 179.0)) {
        return Error{std::string(facingName(facing)) + " camera field of view " + std::to_string(horizontalFovDegrees) +
                     " degrees is outside 1..179 (pinhole model)"};
    }
    const double focal = 0.5 * width / std::tan(0.5 * horizontalFovDegrees * std::numbers::pi / 180.0);
    return fromIntrinsics(facing, width, height, {focal, focal, 0.5 * width, 0.5 * height});
}

Result<CameraModel> CameraModel::fromIntrinsics(CameraFacing facing, int width, int height, Intrinsics intrinsics) {
    const std::string name(facingName(facing));
    if (width < 2 || height < 2 || width > 16384 || height > 16384) {
        return Error{name + " camera size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 2..16384"};
    }
    if (!std::isfinite(intrinsics.fx) || !std::isfinite(intrinsics.fy) || !(intrinsics.fx > 0.0) || !(intrinsics.fy > 0.0) ||
        !std::isfinite(intrinsics.cx) || !std::isfinite(intrinsics.cy)) {
        return Error{name + " camera intrinsics need finite, positive focal lengths and a finite principal point"};
    }
    if (intrinsics.cx <= 0.0 || intrinsics.cx >= width || intrinsics.cy <= 0.0 || intrinsics.cy >= height) {
        return Error{name + " camera principal point lies outside its image"};
    }
    CameraModel model;
    model.facing_ = facing;
    model.width_ = width;
    model.height_ = height;
    model.intrinsics_ = intrinsics;
    return model;
}

double CameraModel::leftAngle() const { return std::atan(intrinsics_.cx / intrinsics_.fx); }
double CameraModel::rightAngle() const { return std::atan((width_ - intrinsics_.cx) / intrinsics_.fx); }
double CameraModel::topAngle() const { return std::atan(intrinsics_.cy / intrinsics_.fy); }
double CameraModel::bottomAngle() const { return std::atan((height_ - intrinsics_.cy) / intrinsics_.fy); }

double CameraModel::horizontalFovDegrees() const { return (leftAngle() + rightAngle()) * 180.0 / std::numbers::pi; }
double CameraModel::verticalFovDegrees() const { return (topAngle() + bottomAngle()) * 180.0 / std::numbers::pi; }

bool CameraModel::project(glm::vec3 deviceDirection, glm::vec2& pixel) const {
    const glm::vec3 c = deviceToFacing(facing_, deviceDirection);
    if (c.z <= 1e-6f) return false;
    pixel = {static_cast<float>(intrinsics_.cx + intrinsics_.fx * c.x / c.z),
             static_cast<float>(intrinsics_.cy + intrinsics_.fy * c.y / c.z)};
    return true;
}

glm::vec3 CameraModel::ray(glm::vec2 pixel) const {
    const glm::vec3 c(static_cast<float>((pixel.x - intrinsics_.cx) / intrinsics_.fx),
                      static_cast<float>((pixel.y - intrinsics_.cy) / intrinsics_.fy), 1.0f);
    return facingToDevice(facing_, glm::normalize(c));
}

}  // namespace glint::camera
