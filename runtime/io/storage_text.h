#pragma once
// Text for cv::FileStorage (camera profiles, frame set manifests), checked before OpenCV parses it from memory.
#include <glint/Result.h>

#include <string>

namespace glint {

// Whether `text` may go to cv::FileStorage(text, READ | MEMORY); the reason does not name the file, the caller
// does. OpenCV 4.6's XML parser dereferences a null pointer on some malformed input (an attribute whose value is
// missing at the end of the text, found by fuzzing), so XML must be well formed first; and FileStorage stops at
// a NUL byte, which a text file cannot hold, so one is an error rather than the end of the text.
Result<bool> checkStorageText(const std::string& text);

}  // namespace glint
