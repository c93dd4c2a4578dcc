#include "io/image_decode.h"

#include "exr_header_check.h"
#include "radiance_decode.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <string_view>
#include <limits>

namespace glint {
namespace {

bool startsWith(std::span<const std::uint8_t> bytes, std::initializer_list<std::uint8_t> signature) {
    return bytes.size() >= signature.size() && std::equal(signature.begin(), signature.end(), bytes.begin());
}

bool isPng(std::span<const std::uint8_t> bytes) { return startsWith(bytes, {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}); }
bool isJpeg(std::span<const std::uint8_t> bytes) { return startsWith(bytes, {0xff, 0xd8, 0xff}); }

// cv::imdecode hands the bytes to the first of its decoders whose signature matches, and two look past the start
// of the file: DICOM ("DICM" at byte 128, GDCM) and GDAL's DTED ("DTED" at byte 140). A PNG, JPEG or OpenEXR file
// with either there would go to that decoder instead of its own (GDCM asserts and aborts on such an EXR, found by
// fuzzing), so such files are refused: the decoder OpenCV picks must be the one the signature names.
bool claimedByAnotherDecoder(std::span<const std::uint8_t> bytes) {
    const auto has = [bytes](std::size_t offset, std::string_view signature) {
        return bytes.size() >= offset + signature.size() &&
               std::equal(signature.begin(), signature.end(), bytes.begin() + static_cast<std::ptrdiff_t>(offset));
    };
    return has(128, "DICM") || has(140, "DTED");
}

}  // namespace

Result<cv::Mat> decodeImageBytes(std::span<const std::uint8_t> bytes, int flags) {
    if (bytes.empty()) return Error{"the file is empty"};
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) return Error{"larger than 2 GiB"};
    if (isRadianceHdr(bytes)) return decodeRadianceHdr(bytes);
    if (isOpenExr(bytes)) {
        if (Result<void> headers = checkExrHeaders(bytes); !headers) return headers.failure();
    } else if (!isPng(bytes) && !isJpeg(bytes)) {
        // OpenCV would try every decoder it was built with (GDCM's DICOM reader takes seconds and gigabytes to
        // refuse some small files, found by fuzzing); Glint reads these four formats only.
        return Error{"not a PNG, JPEG, OpenEXR or Radiance HDR file"};
    }
    if (claimedByAnotherDecoder(bytes)) {
        return Error{"its bytes 128-143 carry a DICOM or DTED signature, which would send it to another decoder"};
    }
    try {
        // imdecode reads from the buffer without copying it; the Mat only wraps the bytes.
        const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8U, const_cast<std::uint8_t*>(bytes.data()));
        cv::Mat image = cv::imdecode(buffer, flags);
        if (image.empty()) return Error{"OpenCV could not decode it (unknown format, truncated or corrupt)"};
        if (image.dims != 2) return Error{"not a 2D image"};
        return image;
    } catch (const cv::Exception& exception) {
        return Error{exception.what()};
    } catch (const std::exception& exception) {
        return Error{exception.what()};
    }
}

}  // namespace glint
