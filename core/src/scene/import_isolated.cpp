// The isolated import (import_isolated.h): fork, limit, import, serialise through a pipe, wait.
#include "sf/scene/import_isolated.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "assimp_import.h"
#include "sf/base/input_file.h"
#include "sf/base/binary_io.h"
#include "sf/scene/scene_cache.h"

namespace sf::scene {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kChildKey = 0x53464348494c4421ull;  // the child's record key
constexpr std::uint64_t kHeadroomBytes = std::uint64_t{1} << 30;

std::function<void()>& testHook() {
  static std::function<void()> hook;
  return hook;
}

// The address space this process has mapped now (the child inherits it all).
std::uint64_t currentAddressSpace() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long pages = 0;
  if (std::fscanf(f, "%llu", &pages) != 1) pages = 0;
  std::fclose(f);
  return pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

bool writeAll(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// The child's message: one tag byte and the length of what follows (8 bytes), then a scene
// record ('S'), an error message ('E'), or nothing ('M': out of memory).
[[noreturn]] void runChild(int fd, const fs::path& path, const LoadOptions& opt, std::uint64_t asLimit) {
  // Default signal dispositions, so that a crash is reported by its signal.
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGPIPE}) ::signal(sig, SIG_DFL);
  if (asLimit > 0) {
    rlimit rl{asLimit, asLimit};
    ::setrlimit(RLIMIT_AS, &rl);
  }
  char tag = 'E';
  std::string msg;
  try {
    if (testHook()) testHook()();
    auto s = importWithAssimp(path, opt);
    if (s.ok()) {
      tag = 'S';
      msg = serializeScene(*s, kChildKey);
    } else {
      msg = s.error().message;
    }
  } catch (const std::bad_alloc&) {
    tag = 'M';
  } catch (const std::exception& e) {
    msg = path.string() + ": cannot import: " + e.what();
  } catch (...) {
    msg = path.string() + ": cannot import: unknown failure";
  }
  if (tag == 'E' && msg.find("bad_alloc") != std::string::npos) tag = 'M';
  if (tag == 'M') msg.clear();
  char head[1 + sizeof(std::uint64_t)];
  head[0] = tag;
  const std::uint64_t n = msg.size();
  std::memcpy(head + 1, &n, sizeof n);
  const bool ok = writeAll(fd, head, sizeof head) && writeAll(fd, msg.data(), msg.size());
  ::_exit(ok ? 0 : 3);
}

}  // namespace

void setIsolatedImportHookForTesting(std::function<void()> hook) { testHook() = std::move(hook); }

Result<Scene> importIsolated(const fs::path& path, const LoadOptions& opt) {
  const std::string where = path.string();
  const std::uint64_t limit = memoryLimitBytes();
  const std::uint64_t asLimit = currentAddressSpace() + limit + kHeadroomBytes;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return Error::at(where, std::string("cannot start the importer: ") + std::strerror(errno));
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return Error::at(where, std::string("cannot start the importer: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    runChild(fds[1], path, opt, asLimit);
  }
  ::close(fds[1]);

  // Read until the child closes its end (it exits), or the time is up.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(std::max(1, opt.importTimeoutSeconds));
  // The message is read into a buffer of the size its header announces (no regrowth).
  std::string msg;
  bool timedOut = false;
  bool sized = false;
  char buf[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) { timedOut = true; break; }
    pollfd p{fds[0], POLLIN, 0};
    int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1 << 30)));
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) { timedOut = true; break; }
    if (r < 0) break;
    ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    msg.append(buf, static_cast<std::size_t>(n));
    if (!sized && msg.size() >= 1 + sizeof(std::uint64_t)) {
      std::uint64_t len = 0;
      std::memcpy(&len, msg.data() + 1, sizeof len);
      if (len < (std::uint64_t{1} << 40)) msg.reserve(1 + sizeof len + len);
      sized = true;
    }
  }
  ::close(fds[0]);
  if (timedOut) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timedOut)
    return Error::at(where, "the importer did not finish within " + std::to_string(opt.importTimeoutSeconds) + " s");
  const std::string oom = "the importer ran out of memory (limit " + formatBytes(limit) + ") reading this file";
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGKILL) return Error::at(where, oom + " (killed)");
    return Error::at(where, "the importer crashed (signal " + std::to_string(sig) + ", " + strsignal(sig) + ") reading this file");
  }
  constexpr std::size_t kHead = 1 + sizeof(std::uint64_t);
  std::uint64_t len = 0;
  if (msg.size() >= kHead) std::memcpy(&len, msg.data() + 1, sizeof len);
  if (msg.size() < kHead || len != msg.size() - kHead || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return Error::at(where, "the importer failed without a result (exit status " + std::to_string(WEXITSTATUS(status)) + ")");
  if (msg[0] == 'M') return Error::at(where, oom);
  if (msg[0] == 'E') return Error{msg.substr(kHead)};
  auto s = deserializeScene(std::string_view(msg).substr(kHead), kChildKey, true);
  if (!s.ok()) return Error::at(where, "the importer's result is damaged: " + s.error().message);
  return std::move(s).value();
}

}  // namespace sf::scene
