#include "sf/base/atomic_file.h"
#include "sf/base/input_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include <unistd.h>

namespace sf {
namespace fs = std::filesystem;

fs::path sideFileFor(const fs::path& target, const char* tag) {
  static std::atomic<unsigned> counter{0};
  fs::path p = target;
  p.replace_filename("." + target.stem().string() + "." + tag + std::to_string(::getpid()) + "_" +
                     std::to_string(counter++) + target.extension().string());
  return p;
}

namespace {

Status ensureParent(const fs::path& path) {
  fs::path parent = path.parent_path();
  if (parent.empty()) return okStatus();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) return Error::at(parent.string(), "cannot create folder: " + ec.message());
  return okStatus();
}
}  // namespace

Status produceFileAtomic(const fs::path& path,
                         const std::function<Status(const fs::path& tmp)>& produce) {
  SF_TRY(ensureParent(path));
  fs::path tmp = sideFileFor(path, "tmp");
  Status st = produce(tmp);
  std::error_code ec;
  if (!st.ok()) {
    fs::remove(tmp, ec);
    return st;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return Error::at(path.string(), "cannot write: " + ec.message());
  }
  return okStatus();
}

Status writeFileAtomic(const fs::path& path, std::span<const std::uint8_t> bytes) {
  return produceFileAtomic(path, [&](const fs::path& tmp) -> Status {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Error::at(path.string(), std::string("cannot open for writing: ") +
                                                  std::strerror(errno));
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) return Error::at(path.string(), "write failed (disk full?)");
    return okStatus();
  });
}

Status writeFileAtomic(const fs::path& path, const std::string& text) {
  return writeFileAtomic(
      path, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()),
                                          text.size()));
}

Result<std::string> readFileText(const fs::path& path) {
  std::error_code ec;
  SF_TRY(checkInputFile(path));
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::at(path.string(), std::string("cannot open: ") + std::strerror(errno));
  // One read into a buffer of the file's size (the caches are tens of MB: no stream copies).
  std::string s(static_cast<std::size_t>(fs::file_size(path, ec)), '\0');
  if (ec) return Error::at(path.string(), "cannot size: " + ec.message());
  in.read(s.data(), static_cast<std::streamsize>(s.size()));
  if (in.gcount() != static_cast<std::streamsize>(s.size())) return Error::at(path.string(), "short read");
  return s;
}

}  // namespace sf
