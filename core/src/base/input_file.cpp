#include "sf/base/input_file.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace sf {
namespace fs = std::filesystem;

namespace {
std::mutex gLimitsMutex;
InputLimits gLimits;

const char* kindOf(mode_t m) {
  if (S_ISDIR(m)) return "a folder";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}
}  // namespace

InputLimits inputLimits() {
  std::lock_guard lock(gLimitsMutex);
  return gLimits;
}

void setInputLimits(const InputLimits& limits) {
  std::lock_guard lock(gLimitsMutex);
  gLimits = limits;
}

std::uint64_t memoryLimitBytes() {
  if (std::uint64_t l = inputLimits().memoryLimitBytes; l > 0) return l;
  long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return std::uint64_t{4} << 30;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 4;
}

std::string formatBytes(std::uint64_t bytes) {
  const char* units[] = {"bytes", "KB", "MB", "GB", "TB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1000.0 && u < 4) { v /= 1000.0; ++u; }
  char buf[48];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : v < 10 ? "%.1f %s" : "%.0f %s", v, units[u]);
  return buf;
}

Status checkMemoryEstimate(std::uint64_t bytes, std::string_view what) {
  const std::uint64_t limit = memoryLimitBytes();
  if (bytes <= limit) return okStatus();
  return Error{std::string(what) + " would need about " + formatBytes(bytes) +
               ", over the memory limit of " + formatBytes(limit) + " (raise it with --memory-limit)"};
}

std::optional<std::uint64_t> parseByteSize(std::string_view text) {
  std::string t;
  for (char c : text)
    if (c != ' ') t += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (t.empty()) return std::nullopt;
  std::size_t i = 0;
  while (i < t.size() && (std::isdigit(static_cast<unsigned char>(t[i])) || t[i] == '.')) ++i;
  if (i == 0) return std::nullopt;
  char* end = nullptr;
  const std::string num = t.substr(0, i);
  const double v = std::strtod(num.c_str(), &end);
  if (end != num.c_str() + num.size() || !std::isfinite(v) || v < 0) return std::nullopt;
  std::string unit = t.substr(i);
  if (!unit.empty() && unit.back() == 'B') unit.pop_back();
  double mult = 1;
  if (unit.empty()) mult = 1;
  else if (unit == "K") mult = 1e3;
  else if (unit == "M") mult = 1e6;
  else if (unit == "G") mult = 1e9;
  else if (unit == "T") mult = 1e12;
  else if (unit == "KI") mult = 1024.0;
  else if (unit == "MI") mult = 1024.0 * 1024;
  else if (unit == "GI") mult = 1024.0 * 1024 * 1024;
  else if (unit == "TI") mult = 1024.0 * 1024 * 1024 * 1024;
  else return std::nullopt;
  const double bytes = v * mult;
  if (bytes > 1.8e19) return std::nullopt;
  return static_cast<std::uint64_t>(bytes);
}

Status checkInputFile(const fs::path& path) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return Error::at(path.string(), "no such file");
    return Error::at(path.string(), std::string("cannot read: ") + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode))
    return Error::at(path.string(), std::string(kindOf(st.st_mode)) + ", not a regular file");
  // Open without blocking (a FIFO swapped in after the stat must not hang us) and close again.
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return Error::at(path.string(), std::string("cannot open: ") + std::strerror(errno));
  ::close(fd);
  return okStatus();
}

Result<fs::path> resolveReferencedFile(const fs::path& referrer, std::string_view ref,
                                       std::string_view what) {
  const std::string where = referrer.string() + ": " + std::string(what) + " \"" + std::string(ref) + "\"";
  if (ref.empty()) return Error{where + ": empty file name"};
  if (ref.find('\0') != std::string_view::npos) return Error{where + ": the name holds a NUL byte"};
  const fs::path r(ref);
  const fs::path base = referrer.parent_path().empty() ? fs::path(".") : referrer.parent_path();
  const bool external = inputLimits().allowExternalFiles;
  if (r.is_absolute() && !external)
    return Error{where + ": an absolute path, outside the model's folder (allow with --allow-external-files)"};
  fs::path p = r.is_absolute() ? r : base / r;
  std::error_code ec;
  if (!external) {
    fs::path canonBase = fs::weakly_canonical(base, ec);
    fs::path canon = fs::weakly_canonical(p, ec);
    if (ec) return Error{where + ": cannot resolve: " + ec.message()};
    auto rel = canon.lexically_relative(canonBase);
    if (rel.empty() || *rel.begin() == "..")
      return Error{where + ": lies outside the model's folder (allow with --allow-external-files)"};
  }
  if (Status st = checkInputFile(p); !st.ok()) return Error{where + ": " + st.error().message.substr(p.string().size() + 2)};
  return p;
}

int jsonNestingExceeds(std::string_view text, int limit) {
  int depth = 0, line = 1;
  bool inString = false, escaped = false;
  for (char c : text) {
    if (c == '\n') ++line;
    if (inString) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') inString = true;
    else if (c == '[' || c == '{') {
      if (++depth > limit) return line;
    } else if (c == ']' || c == '}') {
      if (depth > 0) --depth;
    }
  }
  return 0;
}

}  // namespace sf
