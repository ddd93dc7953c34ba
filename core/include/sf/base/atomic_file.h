// Outputs are written to a temporary file beside the target and renamed into place, so a failed
// run never leaves a half-written file and never clobbers a good one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>

#include "sf/base/result.h"

namespace sf {

// Writes `bytes` to `path` atomically (temp file + rename). Creates missing parent folders.
Status writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);
Status writeFileAtomic(const std::filesystem::path& path, const std::string& text);

// Lets `produce` write to a temporary path of its own (for libraries that insist on a file name,
// such as a video writer); renames it to `path` only if `produce` succeeds, removes it otherwise.
Status produceFileAtomic(const std::filesystem::path& path,
                         const std::function<Status(const std::filesystem::path& tmp)>& produce);

// A file name beside `target` that no other write uses: ".STEM.TAGPID_N.EXT" (hidden; the
// extension kept last, since writers such as OpenCV's pick the format from it).
std::filesystem::path sideFileFor(const std::filesystem::path& target, const char* tag);

// Reads a whole file; the error names the file.
Result<std::string> readFileText(const std::filesystem::path& path);

}  // namespace sf
