#include "io/image_decode.h"

#include "io/exr_header_check.h"

#include <opencv2/imgcodecs.hpp>

#include <limits>

namespace glint {

Result<cv::Mat> decodeImageBytes(std::span<const std::uint8_t> bytes, int flags) {
    if (bytes.empty()) return Error{"the file is empty"};
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) return Error{"larger than 2 GiB"};
    if (isOpenExr(bytes)) {
        if (Result<bool> headers = checkExrHeaders(bytes); !headers) return Error{headers.error()};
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
