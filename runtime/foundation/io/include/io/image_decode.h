#pragma once
// Image file bytes to a cv::Mat: PNG, JPEG and OpenEXR through cv::imdecode, Radiance HDR through Glint's own
// decoder (radiance_decode.h), the format recognised from the bytes and any other format refused. The one way the
// image readers (png_image.h, lighting/environment_image.h, recorded frames, MJPEG camera frames) decode, so that
// the checks OpenCV's codecs lack apply to every file they read.
#include <glint/Result.h>

#include <opencv2/core.hpp>

#include <cstdint>
#include <span>

namespace glint {

// The decoded image (channels in OpenCV's BGR order, `flags` as for cv::imdecode; a Radiance file is always
// CV_32FC3), or why there is none; the reason does not name the file, the caller does.
Result<cv::Mat> decodeImageBytes(std::span<const std::uint8_t> bytes, int flags);

}  // namespace glint
