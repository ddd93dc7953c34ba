// Shared helpers of the fuzz harnesses (fuzz/fuzz_*.cpp). Each harness defines
// LLVMFuzzerTestOneInput over one input surface of sf::core and is built twice: with libFuzzer
// and ASan+UBSan in build-fuzz/ (SF_FUZZ=ON, clang), and as a plain replay executable in the
// ordinary build (tests/fuzz/tests.cmake) that feeds tests/data/fuzz/<harness>/ and
// fuzz/seeds/<harness>/ to the same function.
//
// No harness catches exceptions: core returns Result for bad input, so an exception escaping it
// is a bug, and libFuzzer reports it as a crash (std::terminate -> abort).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include "sf/base/input_file.h"
#include "sf/base/library_quiet.h"

// Prints to the sanitizer's report descriptor when there is one (libFuzzer's -close_fd_mask=2
// closes the program's stderr but keeps that one open); weak, so the replay build links too.
extern "C" void __sanitizer_report_error_summary(const char* error_summary) __attribute__((weak));

namespace sf::fuzz {

// A property the harness checks on top of "does not crash": print and abort, so that libFuzzer
// saves the input.
[[noreturn]] inline void fail(const char* harness, const std::string& what) {
  const std::string msg = std::string(harness) + ": property violated: " + what;
  std::fprintf(stderr, "%s\n", msg.c_str());
  std::fflush(stderr);
  if (__sanitizer_report_error_summary) __sanitizer_report_error_summary(msg.c_str());
  std::abort();
}

// Process-wide set-up, once: small limits so that a few bytes declaring a huge image or a huge
// render are refused quickly (what `--max-image-pixels` / `--memory-limit` give a user), and the
// third-party libraries' stderr left open (LibraryQuiet would otherwise point fd 2 at /dev/null
// while Assimp or OpenCV runs, and a sanitizer report from inside them would be lost).
inline void initOnce() {
  static const bool done = [] {
    InputLimits l = inputLimits();
    l.maxImagePixels = std::uint64_t{1} << 18;  // 0.26 Mpx: decoding stays fast under ASan
    l.memoryLimitBytes = std::uint64_t{1} << 30;
    l.maxTextFileBytes = std::uint64_t{1} << 20;
    setInputLimits(l);
    setLibraryChatter(true);
    return true;
  }();
  (void)done;
}

// A per-process scratch folder (in /dev/shm when there is one: the loaders want paths).
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    std::error_code ec;
    if (const char* env = std::getenv("SF_FUZZ_SCRATCH"); env && *env) {
      std::filesystem::path d = std::filesystem::path(env) / ("sf_fuzz_" + std::to_string(::getpid()));
      std::filesystem::create_directories(d, ec);
      return d;
    }
    std::filesystem::path base = std::filesystem::exists("/dev/shm", ec)
                                     ? std::filesystem::path("/dev/shm")
                                     : std::filesystem::temp_directory_path();
    std::filesystem::path d = base / ("sf_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d, ec);
    std::atexit([] {
      std::error_code ec2;
      std::filesystem::remove_all(scratchDir(), ec2);
    });
    return d;
  }();
  return dir;
}

// Writes the bytes to <scratch>/<stem><ext>, replacing what was there.
inline std::filesystem::path writeScratch(std::string_view stem, std::string_view ext,
                                          const std::uint8_t* data, std::size_t size) {
  std::filesystem::path p = scratchDir() / (std::string(stem) + std::string(ext));
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) fail("fuzz", "cannot write the scratch file " + p.string());
  return p;
}

// Splits the input at the first NUL byte (or returns the whole of it and an empty tail).
inline std::pair<std::string, std::string> splitAtNul(const std::uint8_t* data, std::size_t size) {
  std::string_view s(reinterpret_cast<const char*>(data), size);
  auto z = s.find('\0');
  if (z == std::string_view::npos) return {std::string(s), std::string()};
  return {std::string(s.substr(0, z)), std::string(s.substr(z + 1))};
}

}  // namespace sf::fuzz
