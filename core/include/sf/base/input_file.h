// What input may reach, checked in one place: every file stylefocus reads goes through
// checkInputFile (a FIFO, device or folder would block or mislead a reader), files a model or
// scene names go through resolveReferencedFile (they stay inside the referring file's folder
// unless the user opts in), and the process-wide limits (decoded image size, memory, JSON depth)
// are set once by the application before any work.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "sf/base/result.h"

namespace sf {

struct InputLimits {
  // Decoded images (photos, textures, importance maps) larger than this are refused before
  // decoding (a PNG "decompression bomb" declares a huge size in a few bytes).
  std::uint64_t maxImagePixels = std::uint64_t{1} << 28;  // 268 Mpx, 16384 x 16384
  // Renders and compositions estimated to need more than this stop before they start.
  // 0: a quarter of the machine's physical memory.
  std::uint64_t memoryLimitBytes = 0;
  // Textures and buffers a model names may lie outside the model's folder (absolute paths, "..").
  bool allowExternalFiles = false;
  // JSON (scene, style, strokes) nested deeper than this is refused before parsing.
  int maxJsonDepth = 64;
  // Text inputs (scene, style, strokes files) larger than this are refused unread.
  std::uint64_t maxTextFileBytes = std::uint64_t{64} << 20;
};

InputLimits inputLimits();
void setInputLimits(const InputLimits& limits);

// The memory limit in force in bytes (InputLimits::memoryLimitBytes, or a quarter of RAM).
std::uint64_t memoryLimitBytes();
// "about 3.2 GB"
std::string formatBytes(std::uint64_t bytes);
// Error when `bytes` exceeds memoryLimitBytes():
//   "<what> would need about 41 GB, over the memory limit of 6 GB (--memory-limit)"
Status checkMemoryEstimate(std::uint64_t bytes, std::string_view what);

// "8G", "512M", "1.5GB", "300000" (bytes or a count; K/M/G/T are powers of 1000, Ki/Mi/Gi of
// 1024); nullopt on junk or overflow.
std::optional<std::uint64_t> parseByteSize(std::string_view text);

// The file exists, is a regular file (following symlinks) and can be opened for reading. The
// error names the file and what it is instead ("a FIFO, not a regular file").
Status checkInputFile(const std::filesystem::path& path);

// A file named inside `referrer` (a texture in a model, a model in a scene file): `ref` is
// resolved against the referrer's folder and must stay inside it (no absolute path, no ".."
// escape, after symlinks) unless InputLimits::allowExternalFiles; it must be a regular file.
// Errors read "<referrer>: <what> \"<ref>\": ...".
Result<std::filesystem::path> resolveReferencedFile(const std::filesystem::path& referrer,
                                                    std::string_view ref, std::string_view what);

// The deepest nesting of [ and { in JSON text (strings skipped); stops counting past `limit`.
// Returns the 1-based line where the nesting first exceeded `limit`, or 0 when it never does.
int jsonNestingExceeds(std::string_view text, int limit);

}  // namespace sf
