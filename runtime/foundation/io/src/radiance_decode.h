#pragma once
// Radiance RGBE (.hdr) files decoded from memory. OpenCV 4.6's Radiance decoder, behind cv::imdecode, writes the
// bytes to a temporary file, opens it, and never closes it when its reader throws on a malformed header or
// run-length stream (found by fuzzing), so every bad file cost an application a file descriptor. This decoder
// reads the same files from the bytes themselves and gives the same floats (tested against OpenCV on good files).
#include <glint/Result.h>

#include <opencv2/core.hpp>

#include <cstdint>
#include <span>

namespace glint {

// Whether the bytes begin as a Radiance file does ("#?RADIANCE" or "#?RGBE").
bool isRadianceHdr(std::span<const std::uint8_t> bytes);

// The image as CV_32FC3 in OpenCV's BGR order, or why there is none; the reason does not name the file, the
// caller does. Reads the 32-bit_rle_rgbe format with the standard orientation (-Y height +X width), flat or
// run-length scanlines, and divides by the header's EXPOSURE multipliers as the format defines (OpenCV ignores
// them). A header may claim a size only as large as its pixel data could fill, so a few bytes cannot make it
// allocate gigabytes.
Result<cv::Mat> decodeRadianceHdr(std::span<const std::uint8_t> bytes);

}  // namespace glint
